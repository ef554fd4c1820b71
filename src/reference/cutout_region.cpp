#include "reference/cutout_region.hpp"

#include <algorithm>

namespace shadowfit {

CutoutShadowRegion::CutoutShadowRegion(const Scene& scene) : opaque_(scene), without_(scene) {
  auto cutsOut = [&scene](const StaticMeshSet& set) { return scene.cutsOut(set); };
  if (!scene.hasCutouts()) return;
  for (Material& m : opaque_.materials) m.alphaMode = AlphaMode::Opaque;
  std::erase_if(without_.staticMeshes, cutsOut);
  opaque_.finalize();
  without_.finalize();
  opaqueRays_ = std::make_unique<RayScene>(opaque_);
  withoutRays_ = std::make_unique<RayScene>(without_);
}

void CutoutShadowRegion::update(const SceneFrame& frame) {
  if (!any()) return;
  opaqueRays_->update(frame);
  withoutRays_->update(frame);
}

std::vector<Truth> CutoutShadowRegion::restrict(const PixelSamples& samples, const Light& light, std::vector<Truth> truth) const {
  if (!any()) return std::vector<Truth>(truth.size(), Truth::NotReceiver);
  const std::vector<Truth> opaque = opaqueRays_->traceShadows(samples, light);
  const std::vector<Truth> without = withoutRays_->traceShadows(samples, light);
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (!(opaque[i] == Truth::Shadowed && without[i] == Truth::Lit)) truth[i] = Truth::NotReceiver;
  return truth;
}

}  // namespace shadowfit
