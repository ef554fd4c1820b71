#include "render/caster_pass.hpp"

#include <utility>

namespace shadowfit {
namespace {

constexpr std::pair<CasterPass, const char*> kCasterPassNames[] = {
    {CasterPass::PerLayer, "per-layer"}, {CasterPass::Layered, "layered"}, {CasterPass::Culled, "culled"}};

}  // namespace

const char* toString(CasterPass pass) {
  for (const auto& [value, name] : kCasterPassNames)
    if (value == pass) return name;
  return "?";
}

std::optional<CasterPass> parseCasterPass(std::string_view name) {
  for (const auto& [value, text] : kCasterPassNames)
    if (name == text) return value;
  return std::nullopt;
}

std::vector<std::string> casterPassNames() {
  std::vector<std::string> names;
  for (const auto& [value, name] : kCasterPassNames) names.emplace_back(name);
  return names;
}

}  // namespace shadowfit
