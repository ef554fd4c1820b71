// LiSPSM, the peer warp for the sun (include/shadowfit/lispsm.hpp): the focus body, the warp's
// coverage and its texel distribution, the fallbacks, and its shadows against Embree's truth.
#include <shadowfit/lispsm.hpp>

#include "render/camera.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shadowfit {
namespace {

struct View {
  LightTransform sceneFit;
  glm::mat4 cameraClipFromWorld;
};

View defaultView(const CameraPose& pose) {
  const Scene scene = makeDefaultScene();
  const SceneFrame f = scene.evaluate(0.0);
  View v;
  v.sceneFit = fitToSceneBounds(scene.light(LightType::Sun), f.wsBounds, 2048);
  v.cameraClipFromWorld = cameraMatrices(pose, 16.0f / 9.0f, f.wsBounds).clipFromWorld;
  return v;
}

View defaultPathView() { return defaultView(makeDefaultScene().evaluate(0.0).camera); }

// Clip of `clipFromWorld` at a world point, divided.
glm::dvec3 ndc(const glm::mat4& clipFromWorld, const glm::vec3& p) {
  const glm::dvec4 c = glm::dmat4(clipFromWorld) * glm::dvec4(p, 1.0);
  return glm::dvec3(c) / c.w;
}

bool insideClip(const glm::dmat4& clipFromPoint, const glm::dvec3& p, double slack) {
  const glm::dvec4 c = clipFromPoint * glm::dvec4(p, 1.0);
  return c.w > 0.0 && std::abs(c.x) <= c.w * (1.0 + slack) && std::abs(c.y) <= c.w * (1.0 + slack) && c.z >= -slack * c.w &&
         c.z <= c.w * (1.0 + slack);
}

TEST(Lispsm, FocusBodyLiesInTheCameraFrustumAndTheSceneBox) {
  const View v = defaultPathView();
  const std::vector<glm::dvec3> body = lispsmFocusBody(v.sceneFit, v.cameraClipFromWorld);
  ASSERT_GE(body.size(), 8u);
  const glm::dmat4 worldFromLight = glm::inverse(glm::dmat4(v.sceneFit.lightFromWorld));
  for (const glm::dvec3& p : body) {
    EXPECT_TRUE(insideClip(glm::dmat4(v.sceneFit.clipFromLight), p, 1e-6));
    EXPECT_TRUE(insideClip(glm::dmat4(v.cameraClipFromWorld) * worldFromLight, p, 1e-6));
  }
}

TEST(Lispsm, WarpHoldsTheBodyAndSpendsMoreTexelsNearTheCamera) {
  const Scene scene = makeDefaultScene();
  const CameraPose pose = scene.evaluate(0.0).camera;
  const View v = defaultView(pose);
  const LispsmWarp warp = lispsmWarp(v.sceneFit, v.cameraClipFromWorld);
  ASSERT_TRUE(warp.warped);
  EXPECT_GT(warp.n, 0.0f);
  EXPECT_GT(warp.sinGamma, 0.02f);
  const glm::dmat4 clipFromLight(warp.clipFromLight);
  for (const glm::dvec3& p : lispsmFocusBody(v.sceneFit, v.cameraClipFromWorld)) EXPECT_TRUE(insideClip(clipFromLight, p, 1e-4));
  // Map area per world area on the ground, near the camera's target and twice as far: more near.
  const glm::mat4 clipFromWorld = warp.clipFromLight * v.sceneFit.lightFromWorld;
  const glm::vec3 forward = glm::normalize(pose.wsTarget - pose.wsEye);
  auto density = [&](float distance) {
    glm::vec3 p = pose.wsEye + forward * distance;
    p.y = 0.0f;
    const glm::dvec3 a = ndc(clipFromWorld, p), x = ndc(clipFromWorld, p + glm::vec3(0.01f, 0, 0)),
                     z = ndc(clipFromWorld, p + glm::vec3(0, 0, 0.01f));
    return std::abs((x.x - a.x) * (z.y - a.y) - (x.y - a.y) * (z.x - a.x));
  };
  const float toTarget = glm::distance(pose.wsEye, pose.wsTarget);
  EXPECT_GT(density(toTarget), 1.5 * density(2.0f * toTarget));
}

TEST(Lispsm, ALightAlongTheViewFallsBackToTheUniformMapOfTheBody) {
  const Scene scene = makeDefaultScene();
  const glm::vec3 along = glm::normalize(scene.light(LightType::Sun).wsDirection);
  CameraPose pose;
  pose.wsTarget = glm::vec3(0.0f);
  pose.wsEye = -along * 20.0f;  // looking the way the light travels
  const View v = defaultView(pose);
  const LispsmWarp warp = lispsmWarp(v.sceneFit, v.cameraClipFromWorld);
  EXPECT_FALSE(warp.warped);
  EXPECT_FALSE(warp.empty);
  EXPECT_LT(warp.sinGamma, 0.02f);
  const glm::dmat4 clipFromLight(warp.clipFromLight);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(clipFromLight[c][r]));
  for (const glm::dvec3& p : lispsmFocusBody(v.sceneFit, v.cameraClipFromWorld)) EXPECT_TRUE(insideClip(clipFromLight, p, 1e-4));
}

TEST(Lispsm, ACameraSeeingNoneOfTheSceneKeepsTheSceneFit) {
  CameraPose pose;
  pose.wsEye = glm::vec3(0.0f, 0.0f, 500.0f);
  pose.wsTarget = glm::vec3(0.0f, 0.0f, 600.0f);  // far outside, looking away
  const View v = defaultView(pose);
  const LispsmWarp warp = lispsmWarp(v.sceneFit, v.cameraClipFromWorld);
  EXPECT_TRUE(warp.empty);
  EXPECT_FALSE(warp.warped);
  EXPECT_EQ(warp.clipFromLight, v.sceneFit.clipFromLight);
}

// On the default path (Embree's truth, the frames of LightFitter's quality test) the warp beats
// the orthographic map of the same size, and puts more texels under the worst-served pixels.
TEST(Lispsm, BeatsTheSceneFitOfTheSameSizeOnTheDefaultPath) {
  const Scene scene = makeDefaultScene();
  const std::vector<double> times = {2.0, 8.0, 12.0, 17.0};
  auto measure = [&](FitTechnique technique) {
    RenderSettings s = test::smallFrame(technique, 480, 270, 2048);
    return test::TracedRenderer(scene, s).measure(times);
  };
  const ShadowMetrics basic = measure(FitTechnique::SceneBounds), lispsm = measure(FitTechnique::Lispsm);
  EXPECT_LT(lispsm.mismatch, 0.8 * basic.mismatch);
  EXPECT_GT(lispsm.texelsPerPixelP05, basic.texelsPerPixelP05);
  EXPECT_EQ(lispsm.served, 1.0);
  std::printf("basic@2048 %.4f%% (r p05 %.3f), lispsm@2048 %.4f%% (r p05 %.3f)\n", 100.0 * basic.mismatch, basic.texelsPerPixelP05,
              100.0 * lispsm.mismatch, lispsm.texelsPerPixelP05);
}

}  // namespace
}  // namespace shadowfit
