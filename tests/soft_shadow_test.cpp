// Soft shadows of an area light (Light::size): the truth's visibility (RayScene::traceVisibility)
// against the analytic penumbra of a straight edge under a disc, and the pcss filter
// (shaders/shadowfit/pcss.glsl) against both, on real OpenGL and Embree.
#include "asset/asset_error.hpp"
#include "asset/scene_file.hpp"
#include "gltf/gltf_builder.hpp"
#include "reference/ray_scene.hpp"
#include "reference/soft_shadow_metrics.hpp"
#include "scene/shapes.hpp"
#include "test_support.hpp"

#include <shadowfit/shadow_filter.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iterator>

namespace shadowfit {
namespace {

constexpr float kPlateHeight = 1.0f;
constexpr float kSunDiameterDegrees = 8.0f;

// A 10 m ground and, 1 m above it, an opaque quad over x in [-4, 0], z in [-3, 3]: its edge x = 0
// throws a straight penumbra under the sun straight down; the camera looks at it from the lit side.
Scene plateOverGround(float sunDiameterRadians, float height = kPlateHeight) {
  Scene scene;
  StaticMeshSet ground{"ground", {}, {glm::mat4(1.0f)}};
  shapes::addTiledGround(ground.mesh, {-5.0f, -5.0f}, {5.0f, 5.0f}, 1, 1, glm::vec3(0.7f), glm::vec3(0.7f));
  StaticMeshSet plate{"plate", {}, {glm::mat4(1.0f)}};
  for (const glm::vec2 c : {glm::vec2(-4.0f, -3.0f), glm::vec2(0.0f, -3.0f), glm::vec2(0.0f, 3.0f), glm::vec2(-4.0f, 3.0f)})
    plate.mesh.vertices.push_back(StaticVertex{{c.x, height, c.y}, {0.0f, 1.0f, 0.0f}, glm::vec3(0.5f), glm::vec2(0.0f)});
  plate.mesh.indices = {0, 2, 1, 0, 3, 2};
  scene.staticMeshes.push_back(std::move(ground));
  scene.staticMeshes.push_back(std::move(plate));
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{1.2f, 1.4f, 0.0f}, {-0.1f, 0.0f, 0.0f}, glm::radians(45.0f)}}});
  scene.sun.wsDirection = {0.0f, -1.0f, 0.0f};
  scene.sun.size = sunDiameterRadians;
  scene.finalize();
  return scene;
}

// The share of a uniform disc light that a ground point `x` metres from the hard shadow's edge
// (positive on the lit side) sees past a straight edge `height` above it: the disc's part beyond
// a chord at t = x / (height tan(half angle)), 0 at t <= -1, 1/2 at the edge, 1 at t >= 1.
double analyticVisibility(double x, double height, double tanHalf) {
  const double t = std::clamp(x / (height * tanHalf), -1.0, 1.0);
  return (std::acos(-t) + t * std::sqrt(1.0 - t * t)) / std::acos(-1.0);
}

double tanHalfSun() { return std::tan(0.5 * glm::radians(static_cast<double>(kSunDiameterDegrees))); }

// Ground receivers along x in [-0.3, 0.3] m across the edge, at z = 0.
PixelSamples acrossTheEdge(int count) {
  PixelSamples s;
  s.width = count;
  s.height = 1;
  for (int i = 0; i < count; ++i) {
    const float x = -0.3f + 0.6f * (static_cast<float>(i) + 0.5f) / static_cast<float>(count);
    s.position.emplace_back(x, 0.0f, 0.0f, 1.0f);
    s.normal.emplace_back(0.0f, 1.0f, 0.0f, 1.0f);
    s.shadow.emplace_back(1.0f, 0.0f, 0.0f, -1.0f);
  }
  return s;
}

// The truth's visibility across the edge is the disc's analytic share within the stratified rays'
// noise (256 rays: at most 0.02 off, 0.004 on average), exactly 0 and 1 outside the penumbra,
// whose width is 2 h tan(half angle) = 14 cm.
TEST(SoftShadows, TheTruthsPenumbraUnderADiscLightHasTheAnalyticWidth) {
  const Scene scene = plateOverGround(glm::radians(kSunDiameterDegrees));
  const RayScene rays(scene);
  const PixelSamples s = acrossTheEdge(600);
  const std::vector<float> v = rays.traceVisibility(s, scene.sun, 256);
  const double halfWidth = kPlateHeight * tanHalfSun();
  double worst = 0.0, sum = 0.0;
  int inside = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double x = s.position[i].x;
    const double expected = analyticVisibility(x, kPlateHeight, tanHalfSun());
    if (x < -halfWidth - 0.002) {
      EXPECT_EQ(v[i], 0.0f) << "umbra at x = " << x;
    }
    if (x > halfWidth + 0.002) {
      EXPECT_EQ(v[i], 1.0f) << "fully lit at x = " << x;
    }
    if (std::abs(x) < halfWidth) {
      worst = std::max(worst, std::abs(v[i] - expected));
      sum += std::abs(v[i] - expected);
      ++inside;
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_LT(worst, 0.02);
  EXPECT_LT(sum / inside, 0.004);
}

// A light of size 0, or one ray a receiver, is the hard truth bit for bit.
TEST(SoftShadows, AZeroSizeLightGivesTheHardTruthBitForBit) {
  const Scene scene = plateOverGround(0.0f);
  const RayScene rays(scene);
  const PixelSamples s = acrossTheEdge(600);
  const std::vector<Truth> hard = rays.traceShadows(s, scene.sun);
  int shadowed = 0;
  for (const int n : {64, 1}) {
    Light light = scene.sun;
    light.size = n == 1 ? glm::radians(kSunDiameterDegrees) : 0.0f;
    const std::vector<float> v = rays.traceVisibility(s, light, n);
    for (std::size_t i = 0; i < v.size(); ++i) {
      EXPECT_EQ(v[i], hard[i] == Truth::Lit ? 1.0f : 0.0f) << i;
      shadowed += hard[i] == Truth::Shadowed ? 1 : 0;
    }
  }
  EXPECT_EQ(shadowed, 2 * 300);  // the half under the plate
}

// What pcss (or another filter) measures on the plate's penumbra at a res^2 scene-fit map.
struct PenumbraCensus {
  double meanError = 0.0;  // mean |factor - analytic| over the ground within 2 penumbra widths of the edge
  SoftShadowMetrics metrics;  // against the traced truth
};

PenumbraCensus measurePenumbra(const Scene& scene, FitTechnique technique, const char* filter, int res) {
  RenderSettings settings = test::smallFrame(technique, 320, 180, res);
  settings.fit.filter = *ShadowFilter::parse(filter);
  test::TracedRenderer traced(scene, settings);
  const test::TracedFrame f = traced.frame(0.0);
  const RayScene rays(scene);
  PenumbraCensus c;
  c.metrics = measureSoftShadows(f.samples, f.truth, rays.traceVisibility(f.samples, scene.sun, 256));
  const double halfWidth = kPlateHeight * tanHalfSun();
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < f.samples.position.size(); ++i) {
    const glm::vec3 p(f.samples.position[i]);
    if (!f.samples.isReceiver(i) || std::abs(p.y) > 1e-3f || std::abs(p.x) > 2.0 * halfWidth || std::abs(p.z) > 2.0f) continue;
    sum += std::abs(f.samples.shadow[i].x - analyticVisibility(p.x, kPlateHeight, tanHalfSun()));
    ++count;
  }
  EXPECT_GT(count, 500) << filter;
  c.meanError = count > 0 ? sum / count : 1.0;
  return c;
}

// pcss follows the analytic penumbra across the edge within 0.02 on average and at under a
// quarter of pcf5's error at the same map (measured: basic 0.0058 against pcf5's 0.0628;
// fit-shadowed 0.0080 against 0.0934, its penumbra kept whole by the keep test's cone and its
// strip-shaped crop's two texel sizes followed; lispsm 0.0096, its blockers placed in the world
// through the warp), for the scene fit, the thesis' fit and a warped map.
TEST(SoftShadows, PcssFollowsTheAnalyticPenumbra) {
  const Scene scene = plateOverGround(glm::radians(kSunDiameterDegrees));
  for (FitTechnique technique : {FitTechnique::SceneBounds, FitTechnique::ShadowedPixels, FitTechnique::Lispsm}) {
    const PenumbraCensus pcss = measurePenumbra(scene, technique, "pcss", 1024);
    const PenumbraCensus pcf = measurePenumbra(scene, technique, "pcf5", 1024);
    EXPECT_LT(pcss.meanError, 0.02) << toString(technique);
    EXPECT_LT(pcss.meanError, 0.25 * pcf.meanError) << toString(technique);
    EXPECT_NEAR(pcss.metrics.penumbraWidthRatio(), 1.0, 0.15) << toString(technique);
  }
}

// Under a spot of 0.3 m radius 6 m over the plate's edge (a perspective map: pcss's cone through
// the light's position), pcss follows the traced truth's penumbra at under a quarter of pcf5's
// error and within 20% of its width: measured penumbra MAE 0.0157 (width 0.984) under basic and
// 0.0179 (1.160) under fit-shadowed, against pcf5's 0.1774 (0.183) and 0.2065 (0.046). (Before
// fit-shadowed's taps past its crop read as lit: 0.0328, the lit side of the penumbra too dark.)
TEST(SoftShadows, PcssUnderASpotFollowsTheTruthsPenumbra) {
  Scene scene = plateOverGround(0.0f);
  scene.spot.wsPosition = {0.5f, 6.0f, 0.0f};
  scene.spot.wsDirection = {0.0f, -1.0f, 0.0f};
  scene.spot.outerHalfAngle = 0.6f;
  scene.spot.innerHalfAngle = 0.5f;
  scene.spot.size = 0.3f;
  scene.finalize();
  const RayScene rays(scene);
  std::vector<SoftShadowMetrics> m;
  for (const char* filter : {"pcss", "pcf5"})
    for (FitTechnique technique : {FitTechnique::SceneBounds, FitTechnique::ShadowedPixels}) {
      RenderSettings settings = test::smallFrame(technique, 320, 180, 1024);
      settings.fit.light = LightType::Spot;
      settings.fit.filter = *ShadowFilter::parse(filter);
      test::TracedRenderer traced(scene, settings);
      const test::TracedFrame f = traced.frame(0.0);
      const std::vector<float> vis = rays.traceVisibility(f.samples, scene.spot, 128);
      m.push_back(measureSoftShadows(f.samples, f.truth, vis));
      EXPECT_GT(m.back().penumbraReceivers, 2000) << filter << " " << toString(technique);
    }
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_LT(m[k].penumbraMae, 0.25 * m[k + 2].penumbraMae) << k;
    EXPECT_NEAR(m[k].penumbraWidthRatio(), 1.0, 0.2) << k;
  }
}

// The blocker search and the penumbra are sized in metres: halving the map's resolution leaves
// pcss's penumbra as wide (width ratio against the truth 0.995 at 2048, 0.993 at 1024), where
// pcf5's, sized in texels, doubles (0.200, 0.400).
TEST(SoftShadows, PcssPenumbraDoesNotChangeWithTheShadowResolution) {
  const Scene scene = plateOverGround(glm::radians(kSunDiameterDegrees));
  const double fine = measurePenumbra(scene, FitTechnique::SceneBounds, "pcss", 2048).metrics.penumbraWidthRatio();
  const double coarse = measurePenumbra(scene, FitTechnique::SceneBounds, "pcss", 1024).metrics.penumbraWidthRatio();
  const double pcfFine = measurePenumbra(scene, FitTechnique::SceneBounds, "pcf5", 2048).metrics.penumbraWidthRatio();
  const double pcfCoarse = measurePenumbra(scene, FitTechnique::SceneBounds, "pcf5", 1024).metrics.penumbraWidthRatio();
  EXPECT_NEAR(coarse / fine, 1.0, 0.15);
  EXPECT_GT(pcfCoarse / pcfFine, 1.6);
}

// The light's size from a scene file: a directional light's angular diameter, a local light's
// radius, each refused on the other kind and outside its range.
TEST(SoftShadows, SceneFilesSetTheLightsSize) {
  const std::string folder = test::makeTempFolder("soft-lights");
  test::texturedQuad().writeGlb(folder + "/quad.glb");
  std::ofstream(folder + "/sized.json") << R"({"models": [{"file": "quad.glb"}], "sun": {"angularDiameterDegrees": 0.5},
    "spot": {"radius": 0.25}, "point": {"radius": 0.1},
    "lights": [{"type": "point", "position": [0, 3, 0], "radius": 0.5}, {"type": "directional", "angularDiameterDegrees": 2}]})";
  const Scene scene = loadSceneFile(folder + "/sized.json").scene;
  EXPECT_NEAR(scene.sun.size, glm::radians(0.5f), 1e-7f);
  EXPECT_EQ(scene.spot.size, 0.25f);
  EXPECT_EQ(scene.point.size, 0.1f);
  ASSERT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.lights[0].size, 0.5f);
  EXPECT_NEAR(scene.lights[1].size, glm::radians(2.0f), 1e-7f);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"("sun": {"angularDiameterDegrees": 30})", "sun.angularDiameterDegrees must be a number in [0, 20]"},
      {R"("spot": {"radius": -1})", "spot.radius must be a number in [0, 1000]"},
      {R"("lights": [{"type": "directional", "radius": 1}])", "lights[0].radius is a local light's"},
      {R"("lights": [{"type": "point", "position": [0, 1, 0], "angularDiameterDegrees": 1}])",
       "lights[0].angularDiameterDegrees is a directional light's"},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string path = folder + "/bad" + std::to_string(i) + ".json";
    std::ofstream(path) << R"({"models": [{"file": "quad.glb"}], )" << bad[i].first << "}";
    std::string error;
    try {
      loadSceneFile(path);
    } catch (const AssetError& e) {
      error = e.what();
    }
    EXPECT_NE(error.find(bad[i].second), std::string::npos) << bad[i].first << ": " << error;
  }
}

// compare with --light-size traces the area light's truth and reports against it; bad sizes are
// usage errors naming the option.
TEST(SoftShadows, CompareMeasuresAgainstTheAreaLightAndRefusesBadSizes) {
  const std::string out = test::makeTempFolder("soft-compare");
  const test::CommandResult run = test::runShadowfit({"compare", "--size", "160x90", "--frames", "1", "--time", "6",
                                                      "--light-size", "2", "--truth-rays", "16", "--techniques",
                                                      "basic@1024/pcf5,basic@1024/pcss", "--out", out});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("against the area light's truth (16 rays a receiver)"), std::string::npos) << run.out;
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(in);
  EXPECT_NEAR(metrics.at("light_size").get<double>(), 2.0, 1e-5);  // degrees, through the radians of Light::size
  EXPECT_EQ(metrics.at("truth_rays").get<int>(), 16);
  const nlohmann::json& t = metrics.at("techniques");
  ASSERT_EQ(t.size(), 2u);
  for (const nlohmann::json& technique : t) {
    EXPECT_GE(technique.at("penumbra_receivers").get<long long>(), kMinSoftReceivers);
    EXPECT_TRUE(technique.at("penumbra_mae").is_number());
    EXPECT_TRUE(technique.at("penumbra_width_ratio").is_number());
    EXPECT_TRUE(std::ifstream(out + "/" + technique.at("images").at("visibility_error").get<std::string>()).good());
  }
  EXPECT_LT(t[1].at("visibility_mae").get<double>(), t[0].at("visibility_mae").get<double>()) << "pcss under pcf5";
  EXPECT_TRUE(std::ifstream(out + "/truth_visibility.png").good());
  std::ifstream report(out + "/report.html");
  const std::string html((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("Soft shadows against the area light"), std::string::npos);

  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"render", "--light-size", "30"}, {"render", "--light-size", "30", "--light", "sun"},
           {"render", "--light-size", "-1", "--light", "spot"}, {"render", "--light-size", "wide"},
           {"compare", "--truth-rays", "0"}}) {
    const test::CommandResult r = test::runShadowfit(args);
    EXPECT_EQ(r.exitCode, 2) << args[1] << " " << args[2];
    EXPECT_NE(r.err.find(args[1]), std::string::npos) << r.err;
  }
}

// A penumbra too thin to hold kMinSoftReceivers receivers (a 0.01-degree sun: 4 of them at
// 160x90) has no MAE and no width ratio (they read 0 and up to 342.5 before): null in
// metrics.json, "-" on the console; the umbra's leak, over 770 receivers, stays measured.
TEST(SoftShadows, ANearlyEmptyPenumbraIsNotMeasured) {
  const std::string out = test::makeTempFolder("soft-empty");
  const test::CommandResult run = test::runShadowfit({"compare", "--size", "160x90", "--frames", "1", "--time", "6",
                                                      "--light-size", "0.01", "--truth-rays", "16", "--techniques",
                                                      "basic@1024/pcss", "--out", out});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json t = nlohmann::json::parse(in).at("techniques").at(0);
  EXPECT_LT(t.at("penumbra_receivers").get<long long>(), kMinSoftReceivers);
  EXPECT_TRUE(t.at("penumbra_mae").is_null()) << t.at("penumbra_mae");
  EXPECT_TRUE(t.at("penumbra_width_ratio").is_null()) << t.at("penumbra_width_ratio");
  EXPECT_GE(t.at("umbra_receivers").get<long long>(), kMinSoftReceivers);
  EXPECT_TRUE(t.at("umbra_leak").is_number());
  EXPECT_NE(run.out.find("basic@1024/pcss"), std::string::npos);
  EXPECT_NE(run.out.find("        -         -"), std::string::npos) << run.out;
}

// A plate 2 cm over the ground over x < 0 and another 2 m up over x > 0, under a 0.5-degree sun:
// a footprint on the ground just past x = 0 mixes the two casters' depths in the map, one close
// to the receiver (in umbra of the high plate there): where a variance map's bound leaks most.
Scene twoPlatesOverGround() {
  Scene scene = plateOverGround(glm::radians(0.5f), 0.02f);
  StaticMeshSet upper{"upper plate", {}, {glm::mat4(1.0f)}};
  for (const glm::vec2 c : {glm::vec2(0.0f, -3.0f), glm::vec2(4.0f, -3.0f), glm::vec2(4.0f, 3.0f), glm::vec2(0.0f, 3.0f)})
    upper.mesh.vertices.push_back(StaticVertex{{c.x, 2.0f, c.y}, {0.0f, 1.0f, 0.0f}, glm::vec3(0.5f), glm::vec2(0.0f)});
  upper.mesh.indices = {0, 2, 1, 0, 3, 2};
  scene.staticMeshes.push_back(std::move(upper));
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{1.0f, 0.5f, 0.0f}, {0.05f, 0.0f, 0.0f}, glm::radians(30.0f)}}});
  scene.finalize();
  return scene;
}

// evsm leaks light into the umbra next to overlapping casters, and its bleed reduction bounds the
// leak: the mean factor over the ground in umbra within 4 cm of the plates' seam (the footprint's
// reach at 1024^2): measured 0.0259 at bleed 0, 0.0048 at 0.05 and 0 at 0.2 (every leak there
// bounds below 0.2, and the reduction cuts the bottom 0.2 of the factor away).
TEST(SoftShadows, EvsmLeaksNextToOverlappingCastersAndItsBleedReductionBoundsIt) {
  const Scene scene = twoPlatesOverGround();
  const RayScene rays(scene);
  std::vector<double> leaks;
  for (const float bleed : {0.0f, 0.05f, 0.2f}) {
    RenderSettings settings = test::smallFrame(FitTechnique::SceneBounds, 320, 180, 1024);
    settings.fit.filter = *ShadowFilter::parse("evsm");
    settings.fit.evsmBleed = bleed;
    test::TracedRenderer traced(scene, settings);
    const test::TracedFrame f = traced.frame(0.0);
    const std::vector<float> v = rays.traceVisibility(f.samples, scene.sun, 64);
    double leak = 0.0;
    int umbra = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const glm::vec3 p(f.samples.position[i]);
      if (!f.samples.isReceiver(i) || std::abs(p.y) > 1e-3f || p.x < 0.0f || p.x > 0.04f || v[i] != 0.0f) continue;
      leak += f.samples.shadow[i].x;
      ++umbra;
    }
    EXPECT_GT(umbra, 200);
    leaks.push_back(leak / std::max(umbra, 1));
  }
  EXPECT_GT(leaks[0], 0.01) << "a variance map leaks where two casters overlap";
  LightFitSettings bad;
  bad.evsmBleed = 1.0f;
  ASSERT_TRUE(findProblem(bad).has_value());
  EXPECT_EQ(findProblem(bad)->field, "evsmBleed");
  EXPECT_LT(leaks[1], leaks[0]);
  EXPECT_LE(leaks[2], leaks[1]);
  EXPECT_LT(leaks[2], 0.001);
}

}  // namespace
}  // namespace shadowfit
