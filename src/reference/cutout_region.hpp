// The cut-out casters' shadow region (compare --cutout-region): the receivers that the scene's
// cut-out surfaces (Material::cutsOut), drawn opaque, shadow and that nothing else does. There
// honouring alpha and ignoring it differ, so the measure of the cut-out's error is taken
// there rather than over the whole frame. Two traced copies of the scene: its cut-outs opaque, and
// without them.
#pragma once

#include "reference/ray_scene.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace shadowfit {

class CutoutShadowRegion {
 public:
  explicit CutoutShadowRegion(const Scene& scene);
  // Whether the scene has a static cut-out surface at all (else every region is empty).
  bool any() const { return opaqueRays_ != nullptr; }
  // Re-skins both copies' characters for the frame.
  void update(const SceneFrame& frame);
  // `truth` with every receiver outside the region made NotReceiver.
  std::vector<Truth> restrict(const PixelSamples& samples, const Light& light, std::vector<Truth> truth) const;

 private:
  Scene opaque_, without_;  // the copies the tracers read
  std::unique_ptr<RayScene> opaqueRays_, withoutRays_;
};

}  // namespace shadowfit
