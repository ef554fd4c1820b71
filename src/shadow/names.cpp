// The one table of the settings' value names (include/shadowfit/names.hpp).
#include <shadowfit/names.hpp>

#include <span>

namespace shadowfit {
namespace {

template <typename Enum>
struct Named {
  Enum value;
  const char* name;
};

constexpr Named<FitTechnique> kTechniques[] = {{FitTechnique::SceneBounds, "basic"},
                                               {FitTechnique::VisiblePixels, "fit-visible"},
                                               {FitTechnique::ShadowedPixels, "fit-shadowed"},
                                               {FitTechnique::Cascades, "csm"},
                                               {FitTechnique::CountedPixels, "fit-counted"},
                                               {FitTechnique::Lispsm, "lispsm"}};
constexpr Named<ControlSource> kSources[] = {{ControlSource::ControlTexture, "texture"},
                                             {ControlSource::CameraDepth, "depth"}};
constexpr Named<Reduction> kReductions[] = {{Reduction::GpuMultiGroup, "gpu"},
                                            {Reduction::GpuSingleGroup, "gpu-single-group"},
                                            {Reduction::Cpu, "cpu"}};
constexpr Named<DepthRange> kDepthRanges[] = {{DepthRange::Scene, "scene"}, {DepthRange::Tight, "tight"}};
constexpr Named<LightDepth> kLightDepths[] = {{LightDepth::Projective, "projective"}, {LightDepth::Linear, "linear"}};
constexpr Named<OutsideFit> kOutside[] = {{OutsideFit::Lit, "lit"}, {OutsideFit::CoarseMap, "coarse"}};
constexpr Named<KeepTest> kKeepTests[] = {{KeepTest::Neighbourhood, "nine"}, {KeepTest::MinMap, "min-map"}};
constexpr Named<KeepPlane> kKeepPlanes[] = {{KeepPlane::Receiver, "receiver"}, {KeepPlane::Flat, "flat"}};
constexpr Named<CoarsePass> kCoarsePasses[] = {{CoarsePass::Always, "always"}, {CoarsePass::Auto, "auto"}};
constexpr Named<Stabilize> kStabilize[] = {{Stabilize::Off, "off"}, {Stabilize::Snap, "snap"}};
constexpr Named<LightType> kLights[] = {{LightType::Sun, "sun"}, {LightType::Spot, "spot"}, {LightType::Point, "point"}};
constexpr Named<PartitionLayout> kLayouts[] = {{PartitionLayout::Depth, "depth"},
                                               {PartitionLayout::LightTiles, "tiles"},
                                               {PartitionLayout::Adaptive, "adaptive"},
                                               {PartitionLayout::Auto, "auto"}};

std::span<const Named<FitTechnique>> table(FitTechnique) { return kTechniques; }
std::span<const Named<ControlSource>> table(ControlSource) { return kSources; }
std::span<const Named<Reduction>> table(Reduction) { return kReductions; }
std::span<const Named<DepthRange>> table(DepthRange) { return kDepthRanges; }
std::span<const Named<LightDepth>> table(LightDepth) { return kLightDepths; }
std::span<const Named<OutsideFit>> table(OutsideFit) { return kOutside; }
std::span<const Named<PartitionLayout>> table(PartitionLayout) { return kLayouts; }
std::span<const Named<KeepTest>> table(KeepTest) { return kKeepTests; }
std::span<const Named<KeepPlane>> table(KeepPlane) { return kKeepPlanes; }
std::span<const Named<Stabilize>> table(Stabilize) { return kStabilize; }
std::span<const Named<CoarsePass>> table(CoarsePass) { return kCoarsePasses; }
std::span<const Named<LightType>> table(LightType) { return kLights; }

template <typename Enum>
const char* nameOf(Enum value) {
  for (const Named<Enum>& n : table(Enum{}))
    if (n.value == value) return n.name;
  return "?";
}

}  // namespace

const char* toString(FitTechnique value) { return nameOf(value); }
const char* toString(ControlSource value) { return nameOf(value); }
const char* toString(Reduction value) { return nameOf(value); }
const char* toString(DepthRange value) { return nameOf(value); }
const char* toString(LightDepth value) { return nameOf(value); }
const char* toString(OutsideFit value) { return nameOf(value); }
const char* toString(PartitionLayout value) { return nameOf(value); }
const char* toString(KeepTest value) { return nameOf(value); }
const char* toString(KeepPlane value) { return nameOf(value); }
const char* toString(Stabilize value) { return nameOf(value); }
const char* toString(CoarsePass value) { return nameOf(value); }
const char* toString(LightType value) { return nameOf(value); }

template <typename Enum>
std::optional<Enum> fromString(std::string_view name) {
  for (const Named<Enum>& n : table(Enum{}))
    if (name == n.name) return n.value;
  return std::nullopt;
}

template <typename Enum>
std::vector<std::string> namesOf() {
  std::vector<std::string> names;
  for (const Named<Enum>& n : table(Enum{})) names.emplace_back(n.name);
  return names;
}

#define SHADOWFIT_NAMED_ENUM(Enum)                                       \
  template std::optional<Enum> fromString<Enum>(std::string_view name); \
  template std::vector<std::string> namesOf<Enum>();
SHADOWFIT_NAMED_ENUM(FitTechnique)
SHADOWFIT_NAMED_ENUM(ControlSource)
SHADOWFIT_NAMED_ENUM(Reduction)
SHADOWFIT_NAMED_ENUM(DepthRange)
SHADOWFIT_NAMED_ENUM(LightDepth)
SHADOWFIT_NAMED_ENUM(OutsideFit)
SHADOWFIT_NAMED_ENUM(PartitionLayout)
SHADOWFIT_NAMED_ENUM(KeepTest)
SHADOWFIT_NAMED_ENUM(KeepPlane)
SHADOWFIT_NAMED_ENUM(Stabilize)
SHADOWFIT_NAMED_ENUM(CoarsePass)
SHADOWFIT_NAMED_ENUM(LightType)
#undef SHADOWFIT_NAMED_ENUM

}  // namespace shadowfit
