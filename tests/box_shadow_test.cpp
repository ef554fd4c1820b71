// Basic shadow mapping on the analytic scene: a unit cube 1 m above a plane. Every visible plane
// pixel is classified from geometry alone (its camera ray hit on the plane, and whether the cube
// hides it) and must be lit or shadowed as the geometry says, away from a thin band at the
// shadow's outline.
#include "reference/shadow_metrics.hpp"
#include "render/renderer.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace shadowfit {
namespace {

constexpr int kSize = 256;

bool rayHitsBox(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& lo, const glm::vec3& hi,
                float maxT) {
  float t0 = 0.0f, t1 = maxT;
  for (int a = 0; a < 3; ++a) {
    const float inv = 1.0f / direction[a];
    float tn = (lo[a] - origin[a]) * inv, tf = (hi[a] - origin[a]) * inv;
    if (tn > tf) std::swap(tn, tf);
    t0 = std::max(t0, tn);
    t1 = std::min(t1, tf);
    if (t0 > t1) return false;
  }
  return true;
}

struct Census {
  int expectLit = 0, expectShadow = 0, wrongLit = 0, wrongShadow = 0;
};

// shadowHalfSize: the exact shadow is the square |x|, |z| <= shadowHalfSize on the plane.
Census classifyPlane(LightType light, float shadowHalfSize, float litRadius) {
  test::glContext();
  const Scene scene = makeBoxOverPlaneScene();
  RenderSettings settings;
  settings.width = kSize;
  settings.height = kSize;
  settings.fit.shadowResolution = 512;
  settings.fit.light = light;
  Renderer renderer(scene, settings);
  renderer.render(0.0);
  const Image image = renderer.readColor();
  const glm::mat4 worldFromClip = glm::inverse(renderer.camera().clipFromWorld);
  const glm::vec3 eye = renderer.camera().wsEye;
  const float band = 0.08f;  // a few shadow-map texels and image pixels around the outline
  Census census;
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const float size = static_cast<float>(kSize);
      const glm::vec2 ndc((static_cast<float>(x) + 0.5f) / size * 2.0f - 1.0f,
                          1.0f - (static_cast<float>(y) + 0.5f) / size * 2.0f);
      const glm::vec4 far = worldFromClip * glm::vec4(ndc, 1.0f, 1.0f);
      const glm::vec3 direction = glm::normalize(glm::vec3(far) / far.w - eye);
      if (direction.y >= 0.0f) continue;
      const float t = -eye.y / direction.y;
      const glm::vec3 p = eye + t * direction;
      if (std::abs(p.x) > 4.9f || std::abs(p.z) > 4.9f) continue;
      if (rayHitsBox(eye, direction, {-0.5f, 1.0f, -0.5f}, {0.5f, 2.0f, 0.5f}, t)) continue;
      const float outside = std::max(std::abs(p.x), std::abs(p.z)) - shadowHalfSize;
      if (std::abs(outside) < band) continue;
      if (outside > 0.0f && std::hypot(p.x, p.z) > litRadius) continue;
      const double g = test::srgbToLinear(image.pixel(x, y)[1]);
      const bool shadowed = g < 0.3;  // plane albedo 0.7: lit >= 0.5, ambient only ~ 0.13
      if (outside < 0.0) {
        ++census.expectShadow;
        census.wrongLit += shadowed ? 0 : 1;
      } else {
        ++census.expectLit;
        census.wrongShadow += shadowed ? 1 : 0;
      }
    }
  }
  return census;
}

TEST(BoxShadow, SunOverheadShadowsExactlyTheSquareUnderTheBox) {
  const Census c = classifyPlane(LightType::Sun, 0.5f, 100.0f);
  EXPECT_GT(c.expectShadow, 150);
  EXPECT_GT(c.expectLit, 5000);
  EXPECT_EQ(c.wrongLit, 0);
  EXPECT_EQ(c.wrongShadow, 0);
}

TEST(BoxShadow, SpotOverheadShadowsTheProjectedSquare) {
  // Spot at height 6: the cube's top face (y = 2) projects to half-size 0.5 * 6 / 4 = 0.75. Lit
  // pixels are checked only well inside the cone's inner angle.
  const Census c = classifyPlane(LightType::Spot, 0.75f, 4.0f);
  EXPECT_GT(c.expectShadow, 400);
  EXPECT_GT(c.expectLit, 3000);
  EXPECT_EQ(c.wrongLit, 0);
  EXPECT_EQ(c.wrongShadow, 0);
}


// The box's top face is the surface nearest the light: under an overhead sun it lies on the scene
// fit's near plane. The lookup's bias carries its receivers toward the light, and without a depth
// margin beyond the bounds they fell in front of the near plane and were shadowed by their own
// depth (the whole top face dark). Every technique, both depth ranges, sun and spot.
TEST(BoxShadow, TheFaceNearestTheLightIsLit) {
  test::glContext();
  const Scene scene = makeBoxOverPlaneScene();
  for (const LightType light : {LightType::Sun, LightType::Spot}) {
    for (const FitTechnique technique : {FitTechnique::SceneBounds, FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels}) {
      for (const DepthRange range : {DepthRange::Scene, DepthRange::Tight}) {
        RenderSettings settings = test::smallFrame(technique, 160, 90, 512);
        settings.fit.light = light;
        settings.fit.depthRange = range;
        test::TracedRenderer traced(scene, settings);
        const test::TracedFrame frame = traced.frame(0.0);
        const std::vector<ShadowError> errors = classifyErrors(frame.samples, frame.truth);
        int topFace = 0, topFaceShadowed = 0;
        for (std::size_t i = 0; i < errors.size(); ++i) {
          const glm::vec4& p = frame.samples.position[i];
          if (!frame.samples.isReceiver(i) || p.w < 0.5f || std::abs(p.y - 2.0f) > 1e-3f) continue;
          ++topFace;
          if (frame.truth[i] == Truth::Lit && errors[i] == ShadowError::FalseShadow) ++topFaceShadowed;
        }
        SCOPED_TRACE(std::string(toString(light)) + " technique " + std::to_string(static_cast<int>(technique)) +
                     (range == DepthRange::Tight ? " tight" : " scene"));
        EXPECT_GT(topFace, 50);
        EXPECT_EQ(topFaceShadowed, 0);
      }
    }
  }
}

}  // namespace
}  // namespace shadowfit
