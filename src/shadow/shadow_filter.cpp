#include <shadowfit/shadow_filter.hpp>

namespace shadowfit {
namespace {
constexpr float kPcssCropReachTexels = 8.0f;  // ShadowFilter::radiusTexels
}  // namespace

std::string ShadowFilter::name() const {
  switch (kind) {
    case Kind::Point: return "point";
    case Kind::Bilinear: return "bilinear";
    case Kind::Pcf: return "pcf" + std::to_string(size);
    case Kind::Gaussian: return "gauss" + std::to_string(size);
    case Kind::Castano: return "castano" + std::to_string(size);
    case Kind::Pcss: return "pcss";
    case Kind::Evsm: return "evsm";
  }
  return "?";
}

std::vector<std::string> ShadowFilter::names() {
  std::vector<std::string> out = {"point", "bilinear"};
  for (const char* prefix : {"pcf", "gauss"})
    for (int n = 3; n <= 9; n += 2) out.push_back(prefix + std::to_string(n));
  out.push_back("castano5");
  out.push_back("castano7");
  out.push_back("pcss");
  out.push_back("evsm");
  return out;
}

std::optional<ShadowFilter> ShadowFilter::parse(const std::string& name) {
  if (name == "point") return ShadowFilter{Kind::Point, 1};
  if (name == "bilinear") return ShadowFilter{Kind::Bilinear, 1};
  for (int n = 3; n <= 9; n += 2) {
    if (name == "pcf" + std::to_string(n)) return ShadowFilter{Kind::Pcf, n};
    if (name == "gauss" + std::to_string(n)) return ShadowFilter{Kind::Gaussian, n};
  }
  if (name == "castano5") return ShadowFilter{Kind::Castano, 5};
  if (name == "castano7") return ShadowFilter{Kind::Castano, 7};
  if (name == "pcss") return ShadowFilter{Kind::Pcss, 1};
  if (name == "evsm") return ShadowFilter{Kind::Evsm, 7};
  return std::nullopt;
}

float ShadowFilter::radiusTexels() const {
  switch (kind) {
    case Kind::Point: return 0.0f;
    case Kind::Bilinear: return 1.0f;
    case Kind::Pcf:
    case Kind::Gaussian:
    case Kind::Castano:
    case Kind::Evsm: return 0.5f * static_cast<float>(size + 1);
    case Kind::Pcss: return kPcssCropReachTexels;
  }
  return 0.0f;
}

std::string ShadowFilter::glslDefines() const {
  // pcss takes the layer-choice margin of a 5 x 5 footprint (lookup.glsl).
  const int n = kind == Kind::Point ? 0 : (kind == Kind::Bilinear ? 1 : (kind == Kind::Pcss ? 5 : size));
  return "#define SHADOWFIT_FILTER_SIZE " + std::to_string(n) + "\n#define SHADOWFIT_FILTER_GAUSSIAN " +
         (kind == Kind::Gaussian ? "1" : "0") + "\n#define SHADOWFIT_FILTER_CASTANO " +
         (kind == Kind::Castano ? "1" : "0") + "\n#define SHADOWFIT_FILTER_PCSS " + (kind == Kind::Pcss ? "1" : "0") +
         "\n#define SHADOWFIT_FILTER_EVSM " + (kind == Kind::Evsm ? "1" : "0") + "\n";
}

}  // namespace shadowfit
