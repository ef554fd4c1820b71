// ShadowBias::receiverPlane (adaptive depth bias, Dou et al. 2014): with the slope term off, the
// point-sampled lookup compared at the receiver's own depth shows acne over the lit plaza; compared
// against the receiver's plane at the nearest texel's centre it does not.
#include "render/renderer.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace shadowfit {
namespace {

double mismatchWith(bool receiverPlane) {
  RenderSettings s = test::smallFrame(FitTechnique::SceneBounds, 240, 135, 1024);
  s.fit.bias.slopeTexels = 0.0f;
  s.fit.bias.receiverPlane = receiverPlane;
  const Scene scene = makeDefaultScene();
  test::TracedRenderer traced(scene, s);
  return traced.measure({0.0}).mismatch;
}

TEST(ReceiverPlane, ThePlaneAtTheTexelCentreRemovesTheAcneThatNoSlopeBiasLeaves) {
  test::glContext();
  const double flat = mismatchWith(false), plane = mismatchWith(true);
  std::printf("basic@1024, no slope bias: mismatch %.3f%% at the receiver's depth, %.3f%% against its plane\n", 100.0 * flat,
              100.0 * plane);
  EXPECT_GT(flat, 0.01) << "acne without the slope term";
  EXPECT_LT(plane, 0.25 * flat);
}

}  // namespace
}  // namespace shadowfit
