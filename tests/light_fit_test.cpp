// The scene-bounds light fit (thesis Ch. 2) against matrices worked out by hand.
#include <shadowfit/light_fit.hpp>

#include "scene/builtin_scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shadowfit {
namespace {

// Row-major literal, as one writes a matrix on paper.
glm::mat4 rows(std::initializer_list<float> v) {
  glm::mat4 m(0.0f);
  auto it = v.begin();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[c][r] = *it++;
  return m;
}

void expectMatrixNear(const glm::mat4& actual, const glm::mat4& expected, float tolerance = 1e-5f) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << "row " << r << " column " << c;
}

TEST(LightFit, SunOverheadOrthographicBoxByHand) {
  // Bounds x in [-1, 1], y in [0, 2], z in [-3, 3]; sun straight down. The light looks down -y with
  // up = -z, so light x = world x, light y = -world z. Depth keeps a margin m beyond the bounds on
  // both sides (1% of their depth extent plus 1e-4 of their radius): 0 at y = 2 + m, 1 at y = -m.
  Light sun;
  sun.type = LightType::Sun;
  sun.wsDirection = {0.0f, -1.0f, 0.0f};
  const Aabb bounds{{-1.0f, 0.0f, -3.0f}, {1.0f, 2.0f, 3.0f}};
  const float m = 0.01f * 2.0f + 1e-4f * 0.5f * glm::length(bounds.size());
  const LightTransform fit = fitToSceneBounds(sun, bounds, 1024);
  expectMatrixNear(fit.clipFromWorld(), rows({1.0f, 0.0f, 0.0f, 0.0f,                                 //
                                              0.0f, 0.0f, -1.0f / 3.0f, 0.0f,                         //
                                              0.0f, -1.0f / (2.0f + 2.0f * m), 0.0f, (2.0f + m) / (2.0f + 2.0f * m),  //
                                              0.0f, 0.0f, 0.0f, 1.0f}));
  EXPECT_NEAR(fit.farPlane - fit.nearPlane, 2.0f + 2.0f * m, 1e-5f);
  EXPECT_NEAR(fit.texelSizeAt0, 6.0f / 1024.0f, 1e-7f);  // the longer side, 6 m, over 1024 texels
  EXPECT_EQ(fit.texelSizePerDistance, 0.0f);
}

TEST(LightFit, SpotPerspectiveFrustumByHand) {
  // Spot at (0, 10, 0) looking down with a 45 degree half-angle (tan = 1) over bounds whose depth
  // along the view runs from 8 (y = 2) to 10 (y = 0), with the margin m of the sun's case: near
  // n = 8 - m, far f = 10 + m.
  Light spot;
  spot.type = LightType::Spot;
  spot.wsPosition = {0.0f, 10.0f, 0.0f};
  spot.wsDirection = {0.0f, -1.0f, 0.0f};
  spot.outerHalfAngle = static_cast<float>(M_PI / 4.0);
  const Aabb bounds{{-5.0f, 0.0f, -5.0f}, {5.0f, 2.0f, 5.0f}};
  const float m = 0.01f * 2.0f + 1e-4f * 0.5f * glm::length(bounds.size());
  const float n = 8.0f - m, f = 10.0f + m;
  const LightTransform fit = fitToSceneBounds(spot, bounds, 512);
  EXPECT_NEAR(fit.nearPlane, n, 1e-5f);
  EXPECT_NEAR(fit.farPlane, f, 1e-5f);
  // clip = (x, -z, f / (f - n) * (10 - n - y), 10 - y): depth (clip.z / clip.w) is 0 at the near
  // plane and 1 at the far one.
  expectMatrixNear(fit.clipFromWorld(), rows({1.0f, 0.0f, 0.0f, 0.0f,                                    //
                                              0.0f, 0.0f, -1.0f, 0.0f,                                   //
                                              0.0f, -f / (f - n), 0.0f, f * (10.0f - n) / (f - n),       //
                                              0.0f, -1.0f, 0.0f, 10.0f}),
                   1e-4f);
  EXPECT_NEAR(fit.texelSizePerDistance, 2.0f / 512.0f, 1e-6f);
}

TEST(LightFit, SunFitHoldsEveryCornerOfTheDefaultScene) {
  const Scene scene = makeDefaultScene();
  const SceneFrame frame = scene.evaluate(3.0);
  const LightTransform fit = fitToSceneBounds(scene.sun, frame.wsBounds, 2048);
  for (const glm::vec3& corner : frame.wsBounds.corners()) {
    const glm::vec4 clip = fit.clipFromWorld() * glm::vec4(corner, 1.0f);
    EXPECT_LE(std::abs(clip.x / clip.w), 1.0f + 1e-5f);
    EXPECT_LE(std::abs(clip.y / clip.w), 1.0f + 1e-5f);
    EXPECT_GE(clip.z / clip.w, -1e-5f);
    EXPECT_LE(clip.z / clip.w, 1.0f + 1e-5f);
  }
}

TEST(LightFit, DegenerateBoundsGiveFiniteMatrices) {
  Light sun;
  sun.wsDirection = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  Light spot;
  spot.type = LightType::Spot;
  spot.wsPosition = {0.0f, 0.0f, 0.0f};  // inside the bounds
  spot.wsDirection = {0.0f, -1.0f, 0.0f};
  const Aabb flat{{-1.0f, 0.0f, -1.0f}, {1.0f, 0.0f, 1.0f}};
  const Aabb point{glm::vec3(2.0f), glm::vec3(2.0f)};
  for (const Light& light : {sun, spot}) {
    for (const Aabb& bounds : {Aabb{}, flat, point, Aabb{glm::vec3(-1.0f), glm::vec3(1.0f)}}) {
      const glm::mat4 m = fitToSceneBounds(light, bounds, 1024).clipFromWorld();
      for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(m[c][r])) << toString(light.type);
      EXPECT_NE(glm::determinant(m), 0.0f) << toString(light.type);
    }
  }
}

}  // namespace
}  // namespace shadowfit
