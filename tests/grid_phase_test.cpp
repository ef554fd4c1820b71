// Issue 17's "false shadow at convex rims": on a small asset (a cube with thin plates on its faces)
// under a low sun, fit-shadowed can show more false shadow than basic. The cause is the phase of
// the shadow map's texel grid, not the bias: the sun's light frame keeps world up, so the shadows
// of vertical edges run along texel columns, and along such an edge every pixel errs the same way
// (the point-sampled edge lands on the texel boundary nearest the true edge, up to half a texel
// in or out). Basic's grid is pinned to the scene bounds, so one asset is one draw of that phase;
// the fitted grid draws another each time the crop moves. These tests hold both halves: basic's
// own false shadow swings with nothing but the ground's size (the phase), and over a spread of
// phases the fit adds no false shadow over basic and errs less.
#include "reference/shadow_metrics.hpp"
#include "scene/shapes.hpp"
#include "test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

namespace shadowfit {
namespace {

// A 2 m cube on the ground with a thin 0.6 x 0.6 x 0.04 m plate on its top and on each side face,
// the ground a square of half-size `groundHalfSize` (which moves basic's texel grid against the
// cube's edges), a low sun (about 15 degrees up) and a camera circling at the asset's height.
Scene platedCube(float groundHalfSize) {
  Scene scene;
  scene.name = "plated-cube";
  const glm::vec3 grey(0.7f);
  StaticMeshSet ground{"ground", {}, {glm::mat4(1.0f)}};
  shapes::addTiledGround(ground.mesh, glm::vec2(-groundHalfSize), glm::vec2(groundHalfSize), 8, 8, grey, glm::vec3(0.6f));
  StaticMeshSet cube{"cube", {}, {glm::mat4(1.0f)}};
  shapes::addBox(cube.mesh, glm::translate(glm::mat4(1.0f), {0.0f, 1.0f, 0.0f}), glm::vec3(2.0f), grey);
  const glm::vec3 normals[] = {{1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1}, {0, 1, 0}};
  for (const glm::vec3& n : normals) {
    const glm::vec3 size = glm::mix(glm::vec3(0.6f), glm::vec3(0.04f), glm::abs(n));
    shapes::addBox(cube.mesh, glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 0.0f) + n * 1.02f), size, grey);
  }
  scene.staticMeshes.push_back(std::move(ground));
  scene.staticMeshes.push_back(std::move(cube));
  const float fov = glm::radians(50.0f);
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{5.5f, 3.0f, 5.5f}, {0.0f, 1.0f, 0.0f}, fov}},
                                 CameraKey{3.0, CameraPose{{-2.5f, 3.0f, 7.5f}, {0.0f, 1.0f, 0.0f}, fov}}});
  scene.sun.type = LightType::Sun;
  scene.sun.wsDirection = glm::normalize(glm::vec3(1.0f, -0.3f, 0.5f));
  scene.spot.type = LightType::Spot;
  scene.spot.wsPosition = {4.0f, 6.0f, 4.0f};
  scene.spot.wsDirection = glm::normalize(-scene.spot.wsPosition);
  scene.finalize();
  return scene;
}

struct ErrorCount {
  int falseShadow = 0, falseLit = 0;
};

ErrorCount countErrors(const Scene& scene, FitTechnique technique) {
  RenderSettings settings = test::smallFrame(technique, 480, 270, 1024);
  test::TracedRenderer traced(scene, settings);
  ErrorCount count;
  for (double t = 0.0; t <= 3.0; t += 1.0) {
    const test::TracedFrame frame = traced.frame(t);
    for (const ShadowError e : classifyErrors(frame.samples, frame.truth)) {
      count.falseShadow += e == ShadowError::FalseShadow ? 1 : 0;
      count.falseLit += e == ShadowError::FalseLit ? 1 : 0;
    }
  }
  return count;
}

TEST(GridPhase, BasicsFalseShadowSwingsWithThePhaseAndTheFitAddsNoneOverThePhases) {
  test::glContext();
  int basicLeast = 1 << 30, basicMost = 0;
  ErrorCount basicSum, fitSum;
  for (const float groundHalfSize : {5.0f, 5.37f, 5.71f, 6.13f, 6.52f, 6.9f}) {
    const Scene scene = platedCube(groundHalfSize);
    const ErrorCount basic = countErrors(scene, FitTechnique::SceneBounds);
    const ErrorCount fit = countErrors(scene, FitTechnique::ShadowedPixels);
    std::printf("ground %.2f: basic false shadow %d, false lit %d; fit-shadowed %d, %d\n", groundHalfSize,
                basic.falseShadow, basic.falseLit, fit.falseShadow, fit.falseLit);
    basicLeast = std::min(basicLeast, basic.falseShadow);
    basicMost = std::max(basicMost, basic.falseShadow);
    basicSum.falseShadow += basic.falseShadow;
    basicSum.falseLit += basic.falseLit;
    fitSum.falseShadow += fit.falseShadow;
    fitSum.falseLit += fit.falseLit;
  }
  // The same asset and light, only the grid's phase moved: basic's false shadow changes severalfold.
  EXPECT_GT(basicMost, 3 * std::max(basicLeast, 1));
  // Over the phases the fit's finer texels win: no more false shadow, fewer errors in all.
  EXPECT_LE(fitSum.falseShadow, basicSum.falseShadow);
  EXPECT_LT(fitSum.falseShadow + fitSum.falseLit, basicSum.falseShadow + basicSum.falseLit);
}

}  // namespace
}  // namespace shadowfit
