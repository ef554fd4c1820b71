// The settings' rules, written once (include/shadowfit/light_fit_settings.hpp): the fitter's
// constructor, the testbed's command line and its viewer all ask findProblem().
#include <shadowfit/light_fit_settings.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shadowfit {
namespace {

std::optional<SettingsProblem> problem(const char* field, std::string message) {
  return SettingsProblem{field, std::move(message)};
}

bool finite(float v) { return std::isfinite(v); }

// A point light's set is its six faces of `partitions` layers, served from the camera depth on the GPU.
std::optional<SettingsProblem> pointLightProblem(const LightFitSettings& s) {
  const ResearchSettings& r = s.research;
  if (s.partitions < 1 || s.partitions > kMaxLayersPerFace)
    return problem("partitions", "a point light takes 1.." + std::to_string(kMaxLayersPerFace) + " partitions per cube face, got " +
                                     std::to_string(s.partitions));
  if (s.partitions > 1 && s.technique == FitTechnique::SceneBounds)
    return problem("partitions", "basic (the scene fit) has one layer per cube face; partitions need fit-visible or fit-shadowed");
  if (s.technique == FitTechnique::Cascades || s.technique == FitTechnique::CountedPixels || s.technique == FitTechnique::Lispsm)
    return problem("light", std::string("a point light serves basic, fit-visible and fit-shadowed, not ") + toString(s.technique));
  if (r.source != ControlSource::CameraDepth)
    return problem("research.source", "a point light's faces reduce the camera depth (ControlSource::CameraDepth)");
  if (r.reduction == Reduction::Cpu) return problem("research.reduction", "a point light's faces are reduced on the GPU");
  if (r.outside == OutsideFit::CoarseMap)
    return problem("research.outside", "a point light's lookups outside its faces count as lit (the S' fallback serves the sun and the spot)");
  return std::nullopt;
}

}  // namespace

std::optional<SettingsProblem> findProblem(const LightFitSettings& s) {
  const ResearchSettings& r = s.research;
  if (s.shadowResolution < 16 || s.shadowResolution > 16384)
    return problem("shadowResolution", "must be 16..16384 texels, got " + std::to_string(s.shadowResolution));
  if (r.coarseDivisor < 1 || r.coarseDivisor > s.shadowResolution)
    return problem("research.coarseDivisor", "must be 1..shadowResolution, got " + std::to_string(r.coarseDivisor));
  if (!finite(r.paddingTexels) || r.paddingTexels < 0.0f || r.paddingTexels > 64.0f)
    return problem("research.paddingTexels", "must be 0..64 texels");
  if (s.light != LightType::Point && (s.partitions < 1 || s.partitions > kMaxPartitions))
    return problem("partitions", "must be 1.." + std::to_string(kMaxPartitions) + ", got " + std::to_string(s.partitions));
  if (!finite(s.bias.constantTexels) || !finite(s.bias.slopeTexels) || !finite(s.bias.normalOffsetTexels))
    return problem("bias", "every bias must be a finite number of texels");
  if (!finite(s.layerBlend) || s.layerBlend < 0.0f || s.layerBlend > 1.0f)
    return problem("layerBlend", "must be 0..1 (a fraction of a layer's half width)");
  if (!finite(s.evsmBleed) || s.evsmBleed < 0.0f || s.evsmBleed > 0.95f)
    return problem("evsmBleed", "must be 0..0.95 (the share of the evsm factor cut to 0)");
  if (!finite(s.splitLambda) || s.splitLambda < 0.0f || s.splitLambda > 1.0f) return problem("splitLambda", "must be 0..1");
  if (s.light == LightType::Point) return pointLightProblem(s);
  if (s.technique == FitTechnique::Lispsm && s.light != LightType::Sun)
    return problem("light", "lispsm warps the sun's orthographic map; the spot's map is a perspective already (see docs/design/lispsm.md)");
  if (s.technique == FitTechnique::Lispsm && s.partitions > 1)
    return problem("partitions", "lispsm is one warped map; partitions need csm, fit-visible or fit-shadowed");
  if (s.partitions > 1 && s.technique == FitTechnique::SceneBounds)
    return problem("partitions", "basic (the scene fit) has one layer; partitions need csm, fit-visible or fit-shadowed");
  if (s.technique == FitTechnique::CountedPixels && r.source != ControlSource::CameraDepth)
    return problem("research.source", "fit-counted reduces the camera depth; the control texture serves fit-visible and fit-shadowed");
  if (s.partitions > 1 && r.reduction == Reduction::Cpu && analysesView(s))
    return problem("partitions", "the CPU reduction serves one layer; partitions need the GPU reduction");
  return std::nullopt;
}

void validate(const LightFitSettings& settings) {
  if (const std::optional<SettingsProblem> p = findProblem(settings))
    throw std::invalid_argument("LightFitSettings::" + p->field + ": " + p->message);
}

bool keepsShadowedOnly(const LightFitSettings& s) {
  return s.technique == FitTechnique::ShadowedPixels || s.technique == FitTechnique::CountedPixels;
}
bool analysesView(const LightFitSettings& s) { return s.technique == FitTechnique::VisiblePixels || keepsShadowedOnly(s); }
bool needsCoarsePass(const LightFitSettings& s) { return s.technique == FitTechnique::ShadowedPixels; }
bool warpsFit(const LightFitSettings& s) {
  const bool fits = s.technique == FitTechnique::VisiblePixels || s.technique == FitTechnique::ShadowedPixels;
  return s.warp && fits && s.light == LightType::Sun && s.partitions == 1;
}
bool warpsMap(const LightFitSettings& s) { return s.technique == FitTechnique::Lispsm || warpsFit(s); }

PartitionLayout resolvedLayout(const LightFitSettings& s) {
  if (s.research.layout != PartitionLayout::Auto) return s.research.layout;
  return keepsShadowedOnly(s) ? PartitionLayout::Adaptive : PartitionLayout::Depth;
}

CropSettings cropSettings(const LightFitSettings& s) {
  CropSettings c;
  c.resolution = s.shadowResolution;
  c.paddingTexels = std::max(s.research.paddingTexels, s.filter.radiusTexels() + 1.0f);
  c.tightDepth = s.depthRange == DepthRange::Tight;
  return c;
}

}  // namespace shadowfit
