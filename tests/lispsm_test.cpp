// LiSPSM, the peer warp for the sun (include/shadowfit/lispsm.hpp): the focus body, the warp's
// coverage and its texel distribution, the fallbacks, and its shadows against Embree's truth;
// and the fit inside the warp.
#include <shadowfit/lispsm.hpp>

#include "render/camera.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <shadowfit/light_fitter_probe.hpp>
#include <shadowfit/names.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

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

// The fit inside the warp (LightFitSettings::warp, "+warp"): fit-shadowed reduces, keeps and crops
// in the warped map. On the same frames it beats both the free fit it warps and the warp alone,
// and its worst-served pixels get more texels than the unwarped fit's.
TEST(Lispsm, TheFitInsideTheWarpBeatsTheFitAndTheWarpAlone) {
  const Scene scene = makeDefaultScene();
  const std::vector<double> times = {2.0, 8.0, 12.0, 17.0};
  auto measure = [&](FitTechnique technique, bool warp) {
    RenderSettings s = test::smallFrame(technique, 480, 270, 2048);
    s.fit.stabilize = Stabilize::Off;  // the warp's crop is free: compare it with the free fit
    s.fit.warp = warp;
    test::TracedRenderer traced(scene, s);
    const ShadowMetrics m = traced.measure(times);
    const std::vector<LightLayer> layers = probe::readLayers(traced.renderer().fitter());
    EXPECT_TRUE(layers.at(0).used) << toString(technique) << (warp ? "+warp" : "");
    return m;
  };
  const ShadowMetrics fit = measure(FitTechnique::ShadowedPixels, false), warped = measure(FitTechnique::ShadowedPixels, true);
  const ShadowMetrics lispsm = measure(FitTechnique::Lispsm, false);
  EXPECT_LT(warped.mismatch, fit.mismatch);
  EXPECT_LT(warped.mismatch, lispsm.mismatch);
  EXPECT_GT(warped.texelsPerPixelP05, fit.texelsPerPixelP05);
  EXPECT_GT(warped.served, 0.0);
  std::printf("fit-shadowed@2048+off %.4f%% (r p05 %.3f), +warp %.4f%% (r p05 %.3f), lispsm@2048 %.4f%%\n", 100.0 * fit.mismatch,
              fit.texelsPerPixelP05, 100.0 * warped.mismatch, warped.texelsPerPixelP05, 100.0 * lispsm.mismatch);
}

// The warp serves the fits of the sun with one layer; elsewhere it is ignored (warpsFit), and a
// --techniques entry that asks for it where it cannot serve is refused by name.
TEST(Lispsm, TheWarpServesTheSunsOneLayerFits) {
  LightFitSettings s;
  s.warp = true;
  s.technique = FitTechnique::ShadowedPixels;
  EXPECT_TRUE(warpsFit(s));
  s.technique = FitTechnique::VisiblePixels;
  EXPECT_TRUE(warpsFit(s));
  s.partitions = 4;
  EXPECT_FALSE(warpsFit(s));
  s.partitions = 1;
  s.light = LightType::Spot;
  EXPECT_FALSE(warpsFit(s));
  s.light = LightType::Sun;
  s.technique = FitTechnique::SceneBounds;
  EXPECT_FALSE(warpsFit(s));
  s.warp = false;
  s.technique = FitTechnique::ShadowedPixels;
  EXPECT_FALSE(warpsFit(s));
  const std::string out = test::makeTempFolder("warp-cli");
  for (const char* entry : {"basic@512+warp", "fit-shadowed@4x512+warp"}) {
    const test::CommandResult r = test::runShadowfit({"compare", "--techniques", entry, "--out", out});
    EXPECT_EQ(r.exitCode, 2) << entry;
    EXPECT_NE(r.err.find("+warp serves fit-visible and fit-shadowed of the sun with one layer"), std::string::npos) << r.err;
  }
  // Straight down the sun (the warp's uniform fallback) the warped fit measures, finite.
  const test::CommandResult down = test::runShadowfit({"compare", "--scene", "box", "--size", "160x90", "--light-dir", "0,-1,0",
                                                       "--camera", "0.01,8,0:0,0,0", "--techniques", "fit-shadowed@512+warp",
                                                       "--out", out});
  ASSERT_EQ(down.exitCode, 0) << down.err;
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  EXPECT_TRUE(std::isfinite(m.at("techniques").at(0).at("mismatch").get<double>()));
  EXPECT_EQ(m.at("techniques").at(0).at("warp"), true);
}

}  // namespace
}  // namespace shadowfit
