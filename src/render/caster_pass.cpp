#include "render/caster_pass.hpp"

#include <utility>

namespace shadowfit {
namespace {

constexpr std::pair<CasterDrawing, const char*> kCasterPassNames[] = {
    {CasterDrawing::PerLayer, "per-layer"}, {CasterDrawing::Layered, "layered"}, {CasterDrawing::Culled, "culled"}};

}  // namespace

const char* toString(CasterDrawing pass) {
  for (const auto& [value, name] : kCasterPassNames)
    if (value == pass) return name;
  return "?";
}

std::optional<CasterDrawing> parseCasterPass(std::string_view name) {
  for (const auto& [value, text] : kCasterPassNames)
    if (name == text) return value;
  return std::nullopt;
}

std::vector<std::string> casterPassNames() {
  std::vector<std::string> names;
  for (const auto& [value, name] : kCasterPassNames) names.emplace_back(name);
  return names;
}

std::string casterDrawingProblem(LightType light, CasterDrawing drawing) {
  if (light == LightType::Point && drawing == CasterDrawing::Culled)
    return "culled serves the sun and the spot; a point light draws per-layer or layered";
  return {};
}

}  // namespace shadowfit
