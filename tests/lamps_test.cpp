// The lamps (Scene::lights' spot and point lights): the peers' slot layouts (per-light maps,
// Godot's quadrant atlas), every lamp's shadow against Embree's truth on the box scene, and the
// compare command's lamp mode.
#include "lamps/lamp_fit_atlas.hpp"
#include "lamps/lamp_layout.hpp"
#include "reference/lamp_metrics.hpp"
#include "render/lamp_metrics_pass.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/scene_lights.hpp"
#include "test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

namespace shadowfit {
namespace {

// The default scene with `count` lamps (its --lights).
Scene defaultSceneWithLamps(int count) {
  BuiltinSceneOptions options;
  options.lamps = count;
  return makeDefaultScene(options);
}

// A small frame (the sun's scene fit at 256²) whose lamps `rule` shadows.
RenderSettings lampFrame(int width, int height, const char* rule) {
  RenderSettings settings = test::smallFrame(FitTechnique::SceneBounds, width, height, 256);
  settings.lamps = *parseLampShadows(rule);
  return settings;
}

bool overlap(const LampSlot& a, const LampSlot& b) {
  return a.layer == b.layer && a.x < b.x + b.size && b.x < a.x + a.size && a.y < b.y + b.size && b.y < a.y + a.size;
}

// Every slot inside its layer, no two overlapping, each face's slot its own; the peers' faces of
// a lamp consecutive from its first slot, in face order, of one size.
void expectSoundLayout(const LampLayout& layout, std::span<const Light> lamps, bool peers = true) {
  for (std::size_t i = 0; i < layout.slots.size(); ++i) {
    const LampSlot& s = layout.slots[i];
    EXPECT_GE(s.x, 0);
    EXPECT_GE(s.y, 0);
    EXPECT_LE(s.x + s.size, layout.side);
    EXPECT_LE(s.y + s.size, layout.side);
    EXPECT_GE(s.layer, 0);
    EXPECT_LT(s.layer, layout.layers);
    for (std::size_t j = i + 1; j < layout.slots.size(); ++j) EXPECT_FALSE(overlap(s, layout.slots[j])) << i << " and " << j;
  }
  ASSERT_EQ(layout.faceSlots.size(), lamps.size());
  for (std::size_t k = 0; k < lamps.size(); ++k) {
    for (int f = 0; f < 6; ++f) {
      const int slot = layout.faceSlots[k][static_cast<std::size_t>(f)];
      if (slot < 0) continue;
      EXPECT_LT(f, lampFaceCount(lamps[k]));
      EXPECT_EQ(layout.slots[static_cast<std::size_t>(slot)].lamp, static_cast<int>(k));
      EXPECT_EQ(layout.slots[static_cast<std::size_t>(slot)].face, f);
    }
    const int first = layout.firstSlot[k];
    if (first < 0 || !peers) continue;
    for (int f = 0; f < lampFaceCount(lamps[k]); ++f) {
      EXPECT_EQ(layout.faceSlots[k][static_cast<std::size_t>(f)], first + f);
      EXPECT_EQ(layout.slots[static_cast<std::size_t>(first + f)].size, layout.slots[static_cast<std::size_t>(first)].size);
    }
  }
}

TEST(LampLayout, SlotsNeverOverlapAndStayInsideTheAtlas) {
  const std::vector<Light> lamps = defaultSceneLamps(kMaxDefaultSceneLamps);
  std::mt19937 random(7);
  std::uniform_real_distribution<float> share(0.0f, 1.0f);
  for (const int side : {256, 1024, 8192}) {
    LampLayout previous;
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<float> coverage;
      for (std::size_t k = 0; k < lamps.size(); ++k) coverage.push_back(share(random) < 0.2f ? 0.0f : share(random));
      // Every other trial keeps the last one's slots where they still fit (the frame loop's call).
      const LampLayout atlas = quadrantAtlasLayout(lamps, coverage, side, trial % 2 == 1 ? &previous : nullptr);
      previous = atlas;
      expectSoundLayout(atlas, lamps);
      int shadowed = 0, inView = 0;
      for (std::size_t k = 0; k < lamps.size(); ++k) {
        inView += coverage[k] > 0.0f ? 1 : 0;
        shadowed += atlas.firstSlot[k] >= 0 ? 1 : 0;
      }
      EXPECT_EQ(atlas.inView, inView);
      EXPECT_EQ(atlas.unshadowedInView, inView - shadowed);  // lamps without a slot are counted
      expectSoundLayout(perLightLayout(lamps, coverage, 64), lamps);
    }
  }
}

// Godot's quadrants hold 1 + 4 + 16 + 64 slots: the six faces of a point light fit only in the
// last two (2 + 10 of them), spots fill what is left; the lamps covering more of the screen get the
// larger slots.
TEST(LampLayout, TheQuadrantRuleGivesTheLargerLampsTheLargerSlotsAndCountsWhoGetsNone) {
  std::vector<Light> points(20);
  for (Light& l : points) {
    l.type = LightType::Point;
    l.range = 5.0f;
  }
  std::vector<float> coverage;
  for (std::size_t k = 0; k < points.size(); ++k) coverage.push_back(1.0f - 0.04f * static_cast<float>(k));
  const LampLayout atlas = quadrantAtlasLayout(points, coverage, 4096);
  expectSoundLayout(atlas, points);
  EXPECT_EQ(atlas.inView, 20);
  EXPECT_EQ(atlas.unshadowedInView, 8);
  for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(atlas.slots[static_cast<std::size_t>(atlas.firstSlot[k])].size, 512) << k;
  for (std::size_t k = 2; k < 12; ++k) EXPECT_EQ(atlas.slots[static_cast<std::size_t>(atlas.firstSlot[k])].size, 256) << k;
  for (std::size_t k = 12; k < 20; ++k) EXPECT_EQ(atlas.firstSlot[k], -1) << k;

  // The next frame the first twelve swap their order on screen but each still asks for the same
  // quadrant: each keeps its cells (the cache keeps hitting), where a fresh layout would move the
  // larger cells to the lamps now first.
  std::vector<float> next = coverage;
  for (std::size_t k = 0; k < 12; ++k) next[k] = 0.6f + 0.03f * static_cast<float>(k);
  const LampLayout fresh = quadrantAtlasLayout(points, next, 4096);
  EXPECT_EQ(fresh.slots[static_cast<std::size_t>(fresh.firstSlot[11])].size, 512);
  const LampLayout again = quadrantAtlasLayout(points, next, 4096, &atlas);
  expectSoundLayout(again, points);
  for (std::size_t k = 0; k < 12; ++k)
    for (int f = 0; f < 6; ++f) {
      const LampSlot& a = atlas.slots[static_cast<std::size_t>(atlas.firstSlot[k] + f)];
      const LampSlot& b = again.slots[static_cast<std::size_t>(again.firstSlot[k] + f)];
      EXPECT_EQ(glm::ivec3(a.x, a.y, a.size), glm::ivec3(b.x, b.y, b.size)) << k << " face " << f;
    }

  std::vector<Light> spots(6);
  for (Light& l : spots) l.type = LightType::Spot;
  const std::vector<float> spotCoverage = {0.05f, 1.0f, 0.3f, 0.7f, 0.01f, 0.6f};
  const LampLayout spotAtlas = quadrantAtlasLayout(spots, spotCoverage, 4096);
  auto sizeOf = [&](int k) { return spotAtlas.slots[static_cast<std::size_t>(spotAtlas.firstSlot[static_cast<std::size_t>(k)])].size; };
  EXPECT_EQ(sizeOf(1), 2048);  // the whole screen: the one quadrant-sized slot
  EXPECT_EQ(sizeOf(3), 1024);  // 0.7 of 2048 asks for 1434: the smallest slot above is full, so the next smaller
  EXPECT_EQ(sizeOf(5), 1024);
  EXPECT_EQ(sizeOf(2), 1024);  // 614 fits 1024
  EXPECT_EQ(sizeOf(0), 256);   // 102 takes the smallest, 256
  EXPECT_EQ(sizeOf(4), 256);
}

TEST(LampLayout, ALampWhoseRangeMissesTheViewGetsNoSlot) {
  const glm::mat4 clipFromWorld = glm::perspectiveRH_ZO(glm::radians(60.0f), 16.0f / 9.0f, 0.1f, 100.0f) *
                                  glm::lookAt(glm::vec3(0.0f, 2.0f, 10.0f), glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  std::vector<Light> lamps(3);
  for (Light& l : lamps) {
    l.type = LightType::Point;
    l.range = 4.0f;
  }
  lamps[0].wsPosition = {0.0f, 1.0f, 0.0f};    // in front of the camera
  lamps[1].wsPosition = {0.0f, 1.0f, 30.0f};   // 20 m behind it, out of reach
  lamps[2].wsPosition = {0.0f, 1.0f, 12.0f};   // behind it, but its range holds the camera
  std::vector<float> coverage;
  for (const Light& l : lamps) coverage.push_back(lampScreenCoverage(l.wsPosition, l.range, clipFromWorld));
  EXPECT_GT(coverage[0], 0.1f);
  EXPECT_LT(coverage[0], 1.0f);
  EXPECT_EQ(coverage[1], 0.0f);
  EXPECT_EQ(coverage[2], 1.0f);
  for (const LampLayout& layout : {quadrantAtlasLayout(lamps, coverage, 2048), perLightLayout(lamps, coverage, 256)}) {
    EXPECT_GE(layout.firstSlot[0], 0);
    EXPECT_EQ(layout.firstSlot[1], -1);
    EXPECT_GE(layout.firstSlot[2], 0);
    EXPECT_EQ(layout.inView, 2);
  }
  // fit-atlas draws casters only into the faces the camera may see (faces +z 4, -z 5).
  for (int f = 0; f < 6; ++f) {
    EXPECT_TRUE(lampFaceMayBeSeen(lamps[0], f, lamps[0].range, clipFromWorld)) << f;
    EXPECT_FALSE(lampFaceMayBeSeen(lamps[1], f, lamps[1].range, clipFromWorld)) << f;
  }
  EXPECT_FALSE(lampFaceMayBeSeen(lamps[2], 4, lamps[2].range, clipFromWorld));  // wholly behind the eye
  EXPECT_TRUE(lampFaceMayBeSeen(lamps[2], 5, lamps[2].range, clipFromWorld));   // reaches past it
}

TEST(LampLayout, ParsesTheRulesAndRefusesBadSides) {
  EXPECT_EQ(parseLampShadows("per-light@1024")->rule, LampShadowRule::PerLight);
  EXPECT_EQ(parseLampShadows("atlas@8192")->resolution, 8192);
  EXPECT_EQ(parseLampShadows("none")->rule, LampShadowRule::None);
  EXPECT_FALSE(parseLampShadows("cube@1024")) << "names no lamp rule";
  EXPECT_FALSE(parseLampShadows("basic@1024/pcf5"));
  // A lamp entry named badly: refused with its reason, never read as a sun entry.
  auto problem = [](const char* text) {
    try {
      parseLampShadows(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  for (const char* bad : {"atlas@5000", "atlas@", "atlas@32", "atlas@32768", "atlas@1e3"})
    EXPECT_NE(problem(bad).find("a power of two in 64..16384"), std::string::npos) << bad << ": " << problem(bad);
  EXPECT_EQ(problem("per-light"), "'per-light': per-light@RES takes a power of two in 64..16384");
  // The lamps filter as the sun does, but for the filters that need one light's own map.
  EXPECT_EQ(parseLampShadows("atlas@1024/pcf5")->filter.name(), "pcf5");
  EXPECT_EQ(toString(*parseLampShadows("fit-atlas@1024/castano5+shadowed")), "fit-atlas@1024/castano5+shadowed");
  EXPECT_EQ(toString(*parseLampShadows("atlas@1024/pcf3")), "atlas@1024");  // the default, unsaid
  EXPECT_EQ(toString(*parseLampShadows("atlas@1024/bilinear")), "atlas@1024/bilinear");
  EXPECT_EQ(problem("atlas@1024/pcss"), "'atlas@1024/pcss': the lamps' lookup filters with point, bilinear, pcf, gauss or castano; pcss "
                                        "serves the sun's LightFitter");
  EXPECT_EQ(problem("atlas@1024/box9"), "'atlas@1024/box9': unknown filter 'box9'");
  EXPECT_EQ(problem("none/pcf3"), "'none/pcf3': none shadows nothing and takes no /FILTER");
  EXPECT_EQ(problem("atlas@1024+nocache+cache"), "'atlas@1024+nocache+cache': +nocache contradicts +cache");
  EXPECT_EQ(problem("atlas@1024+cull+nocull"), "'atlas@1024+cull+nocull': +cull contradicts +nocull");
  EXPECT_EQ(problem("atlas@1024+nocull+nocull"), "'atlas@1024+nocull+nocull': +nocull is given twice");
  EXPECT_EQ(problem("none+cache"), "'none+cache': none shadows nothing and takes no flags");
  EXPECT_NE(problem("atlas@1024+fast").find("unknown flag '+fast' (the lamps' flags: +cache, +nocache, +cull, +nocull; fit-atlas also +split, "
                                            "+shadowed, +still)"),
            std::string::npos)
      << problem("atlas@1024+fast");
  EXPECT_EQ(toString(*parseLampShadows("per-light@512")), "per-light@512");
  const std::optional<LampShadowSettings> both = parseLampShadows("atlas@1024+nocull+nocache");
  ASSERT_TRUE(both);
  EXPECT_FALSE(both->cache);
  EXPECT_FALSE(both->cullByReach);
  EXPECT_EQ(toString(*both), "atlas@1024+nocull");  // uncached is every rule's default, unsaid
  EXPECT_TRUE(parseLampShadows("atlas@1024+cache")->cache);
  for (const char* rule : {"atlas@1024", "per-light@1024", "fit-atlas@1024"}) EXPECT_FALSE(parseLampShadows(rule)->cache) << rule;
  EXPECT_EQ(toString(*parseLampShadows("fit-atlas@2048+cache")), "fit-atlas@2048+cache");
  EXPECT_EQ(toString(*parseLampShadows("fit-atlas@2048+split")), "fit-atlas@2048+split");
  EXPECT_TRUE(parseLampShadows("fit-atlas@2048+cache")->holdStill);
  EXPECT_EQ(toString(*parseLampShadows("fit-atlas@2048+still")), "fit-atlas@2048+still");
  EXPECT_NE(problem("atlas@2048+still").find("+still holds fit-atlas's slots still"), std::string::npos);
  EXPECT_NE(problem("atlas@2048+split").find("+split splits fit-atlas's reduction"), std::string::npos);  // only fit-atlas reduces
  for (const char* bad : {"atlas@1024+", "none+"}) EXPECT_NE(problem(bad), "") << bad;
  EXPECT_FALSE(parseLampShadows("+nocache")) << "names no rule";
}

// The box scene lit by two point lights and a spot: each lamp's shadow test agrees with Embree's
// rays on all but a thin outline, in both peers, and with no shadows at all every shadowed pair
// is false-lit (the metrics see what the maps do).
TEST(LampShadows, EveryLampsShadowMatchesTruthOnTheBoxScene) {
  test::glContext();
  Scene scene = makeBoxOverPlaneScene();
  Light a;
  a.type = LightType::Point;
  a.wsPosition = {2.0f, 4.0f, 1.0f};
  a.range = 12.0f;
  a.intensity = 10.0f;
  Light b = a;
  b.wsPosition = {-2.5f, 3.0f, -2.0f};
  Light c;
  c.type = LightType::Spot;
  c.wsPosition = {0.5f, 5.0f, 0.5f};
  c.wsDirection = glm::normalize(glm::vec3(-0.2f, -1.0f, 0.1f));
  c.innerHalfAngle = glm::radians(30.0f);
  c.outerHalfAngle = glm::radians(40.0f);
  c.range = 10.0f;
  scene.lights = {a, b, c};
  RayScene rays(scene);
  for (const char* rule : {"atlas@2048", "per-light@512", "fit-atlas@1024", "fit-atlas@1024+shadowed", "none"}) {
    RenderSettings settings = test::smallFrame(FitTechnique::SceneBounds, 256, 256, 512);
    settings.lamps = *parseLampShadows(rule);
    Renderer renderer(scene, settings);
    LampMetricsPass pass(renderer);
    renderer.render(0.0);
    const LampSamples samples = pass.run();
    rays.update(renderer.frame());
    const std::vector<std::uint64_t> truth = rays.traceLampShadows(samples, renderer.lampShadows()->lamps());
    const LampShadows& lamps = *renderer.lampShadows();
    const LampFrameMetrics m = measureLamps(samples, truth, lamps.lamps(), lamps.layout(), lamps.views());
    ASSERT_EQ(m.perLamp.size(), 3u);
    for (std::size_t k = 0; k < 3; ++k) {
      const LampMetrics& l = m.perLamp[k];
      SCOPED_TRACE(std::string(rule) + ", lamp " + std::to_string(k));
      EXPECT_GT(l.receivers, 5000);
      EXPECT_GT(l.truthShadowed, l.receivers / 50);  // the box's shadow is in view
      if (std::string(rule) == "none") {
        EXPECT_EQ(l.falseLit, l.truthShadowed);
        EXPECT_EQ(l.served, 0);
      } else {
        // +shadowed gives a face S' finds wholly lit no slot: its receivers are lit, unserved.
        if (std::string(rule).ends_with("+shadowed")) EXPECT_LE(l.served, l.receivers);
        else EXPECT_EQ(l.served, l.receivers);
        EXPECT_LT(l.mismatch(), 0.01);
        EXPECT_GT(l.texelsPerPixelP50, 0.5);
      }
    }
  }
}

std::vector<float> readLampDepth(const Renderer& renderer) {
  const LampShadows& lamps = *renderer.lampShadows();
  std::vector<float> depth(static_cast<std::size_t>(lamps.side()) * static_cast<std::size_t>(lamps.side()) *
                           static_cast<std::size_t>(lamps.layers()));
  glGetTextureImage(lamps.depthTexture(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(depth.size() * sizeof(float)),
                    depth.data());
  return depth;
}

// The depth within the layout's slots (fit-atlas writes only those; the rest of its atlas holds
// whatever earlier frames left there), or all of it for the peers.
std::vector<float> slotDepth(const Renderer& renderer) {
  const LampShadows& lamps = *renderer.lampShadows();
  std::vector<float> all = readLampDepth(renderer);
  if (lamps.settings().rule != LampShadowRule::FitAtlas) return all;
  std::vector<float> inside;
  const std::size_t side = static_cast<std::size_t>(lamps.side());
  for (const LampSlot& s : lamps.layout().slots)
    for (int y = s.y; y < s.y + s.size; ++y)
      for (int x = s.x; x < s.x + s.size; ++x) inside.push_back(all[static_cast<std::size_t>(y) * side + static_cast<std::size_t>(x)]);
  return inside;
}

// The cache changes nothing but the work: its maps are bit-equal to redrawing every slot, on a
// still frame (every slot a hit) and after the walker moved (the hits redraw it over the copy);
// for the peers on the CPU, and for fit-atlas with the hits found and copied on the GPU.
TEST(LampShadows, CachedSlotsAreBitEqualToRedrawingAndRedrawTheWalkerWhenItMoves) {
  test::glContext();
  const Scene scene = defaultSceneWithLamps(6);
  for (const char* rule : {"atlas@2048+cache", "per-light@256+cache", "fit-atlas@2048+cache"}) {
    SCOPED_TRACE(rule);
    const RenderSettings cachedSettings = lampFrame(192, 108, rule);
    ASSERT_TRUE(cachedSettings.lamps.cache);
    RenderSettings redrawSettings = cachedSettings;
    redrawSettings.lamps.cache = false;  // fit-atlas: still held still (+still), so the layouts agree
    Renderer cached(scene, cachedSettings), redrawn(scene, redrawSettings);
    cached.render(4.0);
    const long long firstFills = cached.lampShadows()->slotsFilled();
    ASSERT_GT(firstFills, 0);
    EXPECT_EQ(cached.lampShadows()->cacheHits(), 0);
    cached.render(4.0);  // nothing moved
    redrawn.render(4.0);
    EXPECT_EQ(cached.lampShadows()->cacheHits(), firstFills);
    EXPECT_EQ(redrawn.lampShadows()->cacheHits(), 0);
    const std::vector<float> still = slotDepth(cached);
    EXPECT_EQ(still, slotDepth(redrawn));
    cached.render(4.05);  // the walker moved on; the camera too, so some slots may change
    redrawn.render(4.05);
    EXPECT_GT(cached.lampShadows()->cacheHits(), firstFills);
    EXPECT_LT(cached.lampShadows()->cacheHits(), cached.lampShadows()->slotsFilled());
    const std::vector<float> moved = slotDepth(cached);
    EXPECT_EQ(moved, slotDepth(redrawn));
    EXPECT_NE(moved, still);  // the walker's shadow depth moved with it
  }
}

TEST(CompareLamps, WritesPerLampMetricsMeasuresTheFrameWholeAndRefusesScenesWithoutLamps) {
  const std::string out = test::makeTempFolder("compare-lamps");
  const test::CommandResult r = test::runShadowfit({"compare", "--lights", "4", "--size", "160x90", "--frames", "2", "--fps", "1",
                                                    "--lamp-techniques", "per-light@256,atlas@1024", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("techniques").size(), 2u);
  EXPECT_EQ(j.at("lamps").size(), 4u);
  for (const nlohmann::json& t : j.at("techniques")) {
    EXPECT_EQ(t.at("per_lamp").size(), 4u);
    EXPECT_GT(t.at("total").at("receivers").get<long long>(), 1000);
    EXPECT_EQ(t.at("per_frame_mismatch").size(), 2u);
  }
  EXPECT_EQ(j.at("techniques")[0].at("texels").get<long long>(), 256LL * 256 * (6 + 6 + 1 + 6));
  EXPECT_EQ(j.at("techniques")[1].at("texels").get<long long>(), 1024LL * 1024);
  EXPECT_NE(r.out.find("per lamp"), std::string::npos);
  // A rerun into the same folder clears its own files and writes them again.
  EXPECT_EQ(test::runShadowfit({"compare", "--lights", "1", "--size", "64x36", "--lamp-techniques", "atlas@256", "--out", out}).exitCode, 0);

  // Both lists: the sun's run, the lamps' in lamps/, and every pairing's frame, whose mismatch is
  // the two runs' errors over their receivers together (between the sun's and the lamps').
  const test::CommandResult frame = test::runShadowfit({"compare", "--lights", "4", "--size", "160x90", "--techniques", "basic@512",
                                                        "--lamp-techniques", "atlas@1024,per-light@256", "--out", out});
  ASSERT_EQ(frame.exitCode, 0) << frame.err;
  EXPECT_NE(frame.out.find("the frame whole"), std::string::npos) << frame.out;
  EXPECT_TRUE(std::filesystem::exists(out + "/metrics.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/lamps/metrics.json"));
  std::ifstream frameIn(out + "/frame.json");
  const nlohmann::json pairings = nlohmann::json::parse(frameIn).at("pairings");
  ASSERT_EQ(pairings.size(), 2u);
  for (const nlohmann::json& p : pairings) {
    EXPECT_EQ(p.at("light").get<std::string>(), "basic@512");
    EXPECT_GT(p.at("light_receivers").get<long long>(), 1000);
    EXPECT_GT(p.at("lamp_pairs").get<long long>(), 1000);
    const double light = p.at("light_mismatch").get<double>(), lamps = p.at("lamps_mismatch").get<double>();
    const double whole = p.at("frame_mismatch").get<double>();
    EXPECT_GE(whole, std::min(light, lamps) - 1e-12) << p.dump();
    EXPECT_LE(whole, std::max(light, lamps) + 1e-12) << p.dump();
  }
  EXPECT_NE(pairings[0].at("lamps_mismatch"), pairings[1].at("lamps_mismatch"));
  EXPECT_EQ(pairings[0].at("light_mismatch"), pairings[1].at("light_mismatch"));
  const test::CommandResult none = test::runShadowfit({"compare", "--scene", "box", "--lamp-techniques", "atlas@1024", "--out", out});
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_NE(none.err.find("has none"), std::string::npos) << none.err;
}

}  // namespace
}  // namespace shadowfit

namespace shadowfit {
namespace {

// bench times the lamps' pass of each peer and the cached ones' hit rate (the lamps and the
// architecture hold still: after the warm-up every slot starts from the cache).
TEST(BenchLamps, TimesTheLampPassAndCountsTheCacheHits) {
  const std::string out = test::makeTempFolder("bench-lamps");
  const test::CommandResult r =
      test::runShadowfit({"bench", "--lights", "3", "--size", "96x54", "--frames", "2", "--warmup", "1", "--lamp-techniques",
                          "atlas@512+cache,atlas@512", "--json", out + "/bench.json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(out + "/bench.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j.at("configs").size(), 2u);
  const nlohmann::json& cached = j.at("configs")[0];
  const nlohmann::json& redrawn = j.at("configs")[1];
  EXPECT_TRUE(cached.at("passes").contains("lamps"));
  EXPECT_TRUE(redrawn.at("passes").contains("lamps"));
  EXPECT_GT(cached.at("lamp_slots_filled").get<long long>(), 0);
  EXPECT_EQ(cached.at("lamp_cache_hit_rate").get<double>(), 1.0);
  EXPECT_FALSE(redrawn.contains("lamp_cache_hit_rate"));
  EXPECT_NE(r.out.find("lamp hits"), std::string::npos);
  // Both lists: every pairing is a configuration, its frame the sun's passes and the lamps'.
  const test::CommandResult pairs =
      test::runShadowfit({"bench", "--lights", "3", "--size", "96x54", "--frames", "2", "--warmup", "1", "--techniques", "basic@256,csm@2x256",
                          "--lamp-techniques", "atlas@512", "--json", out + "/pairs.json"});
  ASSERT_EQ(pairs.exitCode, 0) << pairs.err;
  std::ifstream pairsIn(out + "/pairs.json");
  const nlohmann::json configs = nlohmann::json::parse(pairsIn).at("configs");
  ASSERT_EQ(configs.size(), 2u);
  EXPECT_EQ(configs[1].at("name").get<std::string>(), "csm@2x256 + atlas@512");
  for (const nlohmann::json& c : configs) {
    EXPECT_TRUE(c.at("passes").contains("lamps")) << c.dump();
    EXPECT_TRUE(c.at("passes").contains("shadow")) << c.dump();
  }
  const test::CommandResult wrongScene = test::runShadowfit({"bench", "--scene", "box", "--sweep", "lights"});
  EXPECT_EQ(wrongScene.exitCode, 2);
}

}  // namespace
}  // namespace shadowfit

namespace shadowfit {
namespace {

// A face's demand: `count` kept pixels in [lo, hi], all asking for a whole-face side of `side`.
LampFaceDemand demandOf(glm::vec2 lo, glm::vec2 hi, int count, float side) {
  LampFaceDemand d;
  d.lo = lo;
  d.hi = hi;
  d.count = count;
  d.demanded = count;
  int bin = 0;
  while (bin + 1 < kLampDemandBins && demandBinSide(bin) < side) ++bin;
  d.demand[static_cast<std::size_t>(bin)] = count;
  return d;
}

// fit-atlas's slots: every face with kept pixels gets one, at least its demand when the atlas has
// room (then grown into the room left); a lamp (or a face) with no kept pixels gets none.
TEST(FitAtlas, SlotsMeetTheDemandsWhenThereIsRoom) {
  std::vector<Light> lamps(3);
  lamps[0].type = LightType::Point;
  lamps[1].type = LightType::Spot;
  lamps[2].type = LightType::Point;
  std::vector<LampFaceDemand> faces(18);
  // Padded by 2% and 0.001 and snapped, the boxes ask for slots of 1024 (half a face wanting
  // 2048), 512 (a whole face wanting 512) and 128 (0.23 of a face wanting 1024).
  faces[0] = demandOf({-0.45f, -0.45f}, {0.45f, 0.45f}, 1000, 2048.0f);
  faces[3] = demandOf({-1.0f, -1.0f}, {1.0f, 1.0f}, 500, 512.0f);
  faces[6] = demandOf({0.0f, 0.0f}, {0.2f, 0.2f}, 50, 1024.0f);
  const LampLayout layout = fitAtlasLayout(lamps, faces, 8192, true);  // held still: the boxes snap
  expectSoundLayout(layout, lamps, false);
  ASSERT_EQ(layout.slots.size(), 3u);
  EXPECT_EQ(layout.firstSlot[2], -1);  // lamp 2 saw nothing
  for (const int f : {1, 2, 4, 5}) EXPECT_EQ(layout.faceSlots[0][static_cast<std::size_t>(f)], -1);
  const std::array<int, 3> slot = {layout.faceSlots[0][0], layout.faceSlots[0][3], layout.faceSlots[1][0]};
  const std::array<int, 3> demanded = {1024, 512, 128};
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_GE(layout.slots[static_cast<std::size_t>(slot[i])].size, 4 * demanded[i]) << i;  // the demand, grown alike twice
  const LampSlot& spot = layout.slots[static_cast<std::size_t>(slot[2])];
  // [-0.005, 0.205] padded, snapped outward to a grid of 1/64 (a sixteenth of its extent, as a power of two).
  EXPECT_FLOAT_EQ(spot.crop.x, -1.0f / 64.0f);
  EXPECT_FLOAT_EQ(spot.crop.z, 14.0f / 64.0f);
  EXPECT_FLOAT_EQ(spot.crop.w, 14.0f / 64.0f);
}

// Held still, a face that keeps its size keeps its place when another changes (so its cache can
// hit), where a fresh packing would move it; no slot overlaps.
TEST(FitAtlas, SlotsThatKeepTheirSizeKeepTheirPlace) {
  std::vector<Light> lamps(4);
  for (Light& l : lamps) l.type = LightType::Spot;
  std::vector<LampFaceDemand> faces(24);
  for (int k = 0; k < 4; ++k) faces[static_cast<std::size_t>(6 * k)] = demandOf({-1.0f, -1.0f}, {1.0f, 1.0f}, 400 - 50 * k, 1024.0f);
  const LampLayout first = fitAtlasLayout(lamps, faces, 1024, true);  // four slots of 512, the cap
  expectSoundLayout(first, lamps, false);
  ASSERT_EQ(first.slots.size(), 4u);
  // Lamp 0's face now needs less: a fresh packing puts the three others first, each a quadrant on.
  std::vector<LampFaceDemand> shrunk = faces;
  shrunk[0] = demandOf({-1.0f, -1.0f}, {1.0f, 1.0f}, 400, 128.0f);
  const LampLayout fresh = fitAtlasLayout(lamps, shrunk, 1024, true);
  const LampLayout kept = fitAtlasLayout(lamps, shrunk, 1024, true, &first);
  expectSoundLayout(kept, lamps, false);
  ASSERT_EQ(kept.slots.size(), 4u);
  EXPECT_LT(kept.slots[0].size, first.slots[0].size);
  int movedFresh = 0;
  for (std::size_t k = 1; k < 4; ++k) {
    const LampSlot &a = first.slots[k], &b = kept.slots[k];
    ASSERT_EQ(a.size, b.size) << k;
    EXPECT_EQ(glm::ivec2(a.x, a.y), glm::ivec2(b.x, b.y)) << k;
    movedFresh += glm::ivec2(a.x, a.y) != glm::ivec2(fresh.slots[k].x, fresh.slots[k].y) ? 1 : 0;
  }
  EXPECT_EQ(movedFresh, 3) << "a fresh packing moves all three: what keeping the place saves";
}

// Too little room: every face gives up resolution alike (one halving), none is dropped, and what
// room is left goes to the faces with the most kept pixels.
TEST(FitAtlas, SlotsShrinkAlikeWhenTheAtlasIsTooSmall) {
  std::vector<Light> lamps(2);
  lamps[0].type = LightType::Point;
  lamps[1].type = LightType::Spot;
  std::vector<LampFaceDemand> faces(12);
  for (int f = 0; f < 6; ++f) faces[static_cast<std::size_t>(f)] = demandOf({-1.0f, -1.0f}, {1.0f, 1.0f}, 600 - 100 * f, 1024.0f);
  faces[6] = demandOf({-1.0f, -1.0f}, {1.0f, 1.0f}, 50, 256.0f);
  const LampLayout layout = fitAtlasLayout(lamps, faces, 1024);  // six faces of 512 (the cap) do not fit
  expectSoundLayout(layout, lamps, false);
  ASSERT_EQ(layout.slots.size(), 7u);
  long long area = 0;
  for (const LampSlot& s : layout.slots) area += static_cast<long long>(s.size) * s.size;
  EXPECT_LE(area, 1024LL * 1024);
  for (int f = 0; f < 6; ++f) {
    const int size = layout.slots[static_cast<std::size_t>(layout.faceSlots[0][static_cast<std::size_t>(f)])].size;
    EXPECT_EQ(size, f < 3 ? 512 : 256) << f;  // halved to 256, then the three with the most pixels back to 512
  }
  EXPECT_EQ(layout.slots[static_cast<std::size_t>(layout.faceSlots[1][0])].size, 256);
}

// The one reduction on the GPU equals the same reduction on the CPU of the read-back camera
// depth, for every lamp and face: the kept pixels' count and box.
TEST(FitAtlas, TheReductionEqualsACpuReductionOfTheCameraDepth) {
  test::glContext();
  const Scene scene = defaultSceneWithLamps(9);
  const RenderSettings settings = lampFrame(160, 90, "fit-atlas@1024");
  Renderer renderer(scene, settings);
  renderer.render(6.0);
  const LampShadows& lamps = *renderer.lampShadows();
  const std::vector<LampFaceDemand>& gpu = lamps.demands();
  ASSERT_EQ(gpu.size(), 6 * lamps.lamps().size());
  std::vector<float> depth(160 * 90);
  glGetTextureImage(renderer.cameraDepthTexture(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(depth.size() * sizeof(float)),
                    depth.data());
  const glm::mat4 worldFromClip = glm::inverse(renderer.camera().clipFromWorld);
  std::vector<LampFaceDemand> cpu(gpu.size());
  for (int y = 0; y < 90; ++y)
    for (int x = 0; x < 160; ++x) {
      const float z = depth[static_cast<std::size_t>(y) * 160 + static_cast<std::size_t>(x)];
      if (z >= 1.0f) continue;
      const glm::vec4 w = worldFromClip * glm::vec4((static_cast<float>(x) + 0.5f) / 160.0f * 2.0f - 1.0f,
                                                    (static_cast<float>(y) + 0.5f) / 90.0f * 2.0f - 1.0f, z, 1.0f);
      const glm::vec3 p = glm::vec3(w) / w.w;
      for (std::size_t k = 0; k < lamps.lamps().size(); ++k) {
        const Light& lamp = lamps.lamps()[k];
        const glm::vec3 d = p - lamp.wsPosition;
        const float distance = glm::length(d);
        if (distance >= lamps.reach()[k]) continue;
        int face = 0;
        if (lamp.type == LightType::Point) face = cubeFaceOf(d);
        else if (glm::dot(d / distance, glm::normalize(lamp.wsDirection)) <= std::cos(lamp.outerHalfAngle)) continue;
        const glm::vec4 clip = lampFaceView(lamp, face, lamps.reach()[k]) * glm::vec4(p, 1.0f);
        const glm::vec2 c = glm::vec2(clip) / clip.w;
        if (std::abs(c.x) > 1.0f || std::abs(c.y) > 1.0f) continue;
        LampFaceDemand& f = cpu[6 * k + static_cast<std::size_t>(face)];
        f.lo = glm::min(f.lo, c);
        f.hi = glm::max(f.hi, c);
        ++f.count;
      }
    }
  int faces = 0;
  for (std::size_t i = 0; i < gpu.size(); ++i) {
    SCOPED_TRACE("lamp " + std::to_string(i / 6) + " face " + std::to_string(i % 6));
    EXPECT_NEAR(gpu[i].count, cpu[i].count, std::max(2.0, 0.002 * cpu[i].count));
    if (cpu[i].count < 10) continue;
    ++faces;
    EXPECT_NEAR(gpu[i].lo.x, cpu[i].lo.x, 2e-3f);
    EXPECT_NEAR(gpu[i].lo.y, cpu[i].lo.y, 2e-3f);
    EXPECT_NEAR(gpu[i].hi.x, cpu[i].hi.x, 2e-3f);
    EXPECT_NEAR(gpu[i].hi.y, cpu[i].hi.y, 2e-3f);
    EXPECT_GT(gpu[i].demanded, gpu[i].count / 3);  // most kept pixels have neighbours on their surface
  }
  EXPECT_GE(faces, 8);  // the view reaches many faces
  // +split (one dispatch per lamp, what N single-light reductions cost) gathers the same figures.
  Renderer split(scene, lampFrame(160, 90, "fit-atlas@1024+split"));
  split.render(6.0);
  const std::vector<LampFaceDemand>& alone = split.lampShadows()->demands();
  ASSERT_EQ(alone.size(), gpu.size());
  for (std::size_t i = 0; i < gpu.size(); ++i) {
    EXPECT_EQ(alone[i].count, gpu[i].count) << i;
    EXPECT_EQ(alone[i].demand, gpu[i].demand) << i;
    EXPECT_EQ(alone[i].lo, gpu[i].lo) << i;
  }
}

}  // namespace
}  // namespace shadowfit

namespace shadowfit {
namespace {

// Expects `gpu` (the slots lamp_allocate.comp wrote, read back) to be `cpu` (fitAtlasLayout of the
// same figures) slot by slot, and their views the views of the CPU's slots.
void expectSameSlots(const LampShadows& lamps, const LampLayout& gpu, const LampLayout& cpu) {
  expectSoundLayout(gpu, lamps.lamps(), false);
  ASSERT_EQ(gpu.slots.size(), cpu.slots.size());
  ASSERT_EQ(lamps.views().size(), gpu.slots.size());
  EXPECT_EQ(gpu.inView, cpu.inView);
  for (std::size_t i = 0; i < gpu.slots.size(); ++i) {
    const LampSlot &g = gpu.slots[i], &c = cpu.slots[i];
    SCOPED_TRACE("slot " + std::to_string(i));
    EXPECT_EQ(g.lamp, c.lamp);
    EXPECT_EQ(g.face, c.face);
    EXPECT_EQ(g.size, c.size);
    EXPECT_EQ(g.requested, c.requested);
    EXPECT_EQ(g.x, c.x);
    EXPECT_EQ(g.y, c.y);
    for (int a = 0; a < 4; ++a) EXPECT_NEAR(g.crop[a], c.crop[a], 1e-6f);
    const LampView view = lampSlotView(lamps.lamps()[static_cast<std::size_t>(c.lamp)], c, lamps.reach()[static_cast<std::size_t>(c.lamp)]);
    float scale = 0.0f, worst = 0.0f;
    for (int col = 0; col < 4; ++col)
      for (int row = 0; row < 4; ++row) {
        scale = std::max(scale, std::abs(view.clipFromWorld[col][row]));
        worst = std::max(worst, std::abs(view.clipFromWorld[col][row] - lamps.views()[i].clipFromWorld[col][row]));
      }
    EXPECT_LT(worst, 1e-5f * scale);
    EXPECT_NEAR(lamps.views()[i].texelPerDistance, view.texelPerDistance, 1e-5f * view.texelPerDistance);
  }
}

// fit-atlas's slots come from the GPU (lamp_allocate.comp), nothing read back on the frame's
// path; they are the CPU rule's (fitAtlasLayout) for the same figures, slot by slot, on a first
// frame and on the next (its hysteresis reading the first's slots), with room to spare and with
// too little (every face gives up resolution, none is dropped), and so are their views.
TEST(FitAtlas, TheGpuSlotsAreTheCpuRuleOfTheSameFigures) {
  test::glContext();
  const Scene scene = defaultSceneWithLamps(16);
  std::size_t roomySlots = 0;
  for (const char* rule : {"fit-atlas@4096", "fit-atlas@256", "fit-atlas@4096+cache"}) {
    SCOPED_TRACE(rule);
    const RenderSettings settings = lampFrame(320, 180, rule);
    const bool still = settings.lamps.holdStill;  // snapped, with hysteresis (implied by +cache)
    Renderer renderer(scene, settings);
    renderer.render(3.0);
    const LampShadows& lamps = *renderer.lampShadows();
    const LampLayout first = lamps.layout();
    expectSameSlots(lamps, first, fitAtlasLayout(lamps.lamps(), lamps.demands(), lamps.side(), still));
    EXPECT_GT(first.slots.size(), 10u);
    long long area = 0;
    for (const LampSlot& slot : first.slots) area += static_cast<long long>(slot.size) * slot.size;
    EXPECT_LE(area, static_cast<long long>(lamps.side()) * lamps.side());
    if (lamps.side() == 4096 && !still) roomySlots = first.slots.size();
    else EXPECT_EQ(first.slots.size(), roomySlots);  // too small: all smaller, none dropped
    renderer.render(3.05);
    expectSameSlots(lamps, lamps.layout(), fitAtlasLayout(lamps.lamps(), lamps.demands(), lamps.side(), still, &first));
  }
}

// fit-atlas +shadowed (thesis §3.2 against the coarse S' atlas): each face's crop lies inside the
// crop fit-visible gives it on the same frame, the faces S' finds wholly lit get none, and the
// crops cover less of their faces in all.
TEST(FitAtlas, KeepShadowedCropsToTheReceiversOfShadow) {
  test::glContext();
  const Scene scene = defaultSceneWithLamps(9);
  Renderer visible(scene, lampFrame(320, 180, "fit-atlas@2048"));
  Renderer shadowed(scene, lampFrame(320, 180, "fit-atlas@2048+shadowed"));
  visible.render(5.0);
  shadowed.render(5.0);
  const LampLayout &all = visible.lampShadows()->layout(), &kept = shadowed.lampShadows()->layout();
  ASSERT_GT(kept.slots.size(), 3u);
  double allArea = 0.0, keptArea = 0.0;
  for (const LampSlot& s : kept.slots) {
    SCOPED_TRACE("lamp " + std::to_string(s.lamp) + " face " + std::to_string(s.face));
    const int v = all.faceSlots[static_cast<std::size_t>(s.lamp)][static_cast<std::size_t>(s.face)];
    ASSERT_GE(v, 0);
    const glm::vec4 outer = all.slots[static_cast<std::size_t>(v)].crop;
    EXPECT_GE(s.crop.x, outer.x);
    EXPECT_GE(s.crop.y, outer.y);
    EXPECT_LE(s.crop.z, outer.z);
    EXPECT_LE(s.crop.w, outer.w);
    keptArea += static_cast<double>((s.crop.z - s.crop.x) * (s.crop.w - s.crop.y));
  }
  for (const LampSlot& s : all.slots) allArea += static_cast<double>((s.crop.z - s.crop.x) * (s.crop.w - s.crop.y));
  EXPECT_LE(kept.slots.size(), all.slots.size());
  EXPECT_LT(keptArea, 0.8 * allArea);
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// fit-atlas with a lamp far from anything the camera sees (no slot), a point light at the very
// eye (the camera inside its reach, at the lamp) and a spot aimed straight up: every view stays
// finite, every lamp that sees a pixel is served, and the metrics are numbers.
TEST(FitAtlas, ALampThatSeesNothingGetsNoSlotAndDegeneratePlacementsStayFinite) {
  test::glContext();
  Scene scene = makeBoxOverPlaneScene();
  Light far;
  far.type = LightType::Point;
  far.wsPosition = {100.0f, 3.0f, 100.0f};
  far.range = 5.0f;
  Light atEye = far;
  atEye.wsPosition = scene.evaluate(0.0).camera.wsEye;
  atEye.range = 20.0f;
  Light up;
  up.type = LightType::Spot;
  up.wsPosition = {0.0f, 0.5f, 2.0f};
  up.wsDirection = {0.0f, 1.0f, 0.0f};
  up.outerHalfAngle = glm::radians(89.0f);
  up.innerHalfAngle = glm::radians(80.0f);
  up.range = 10.0f;
  scene.lights = {far, atEye, up};
  RayScene rays(scene);
  Renderer renderer(scene, lampFrame(128, 128, "fit-atlas@1024"));
  LampMetricsPass pass(renderer);
  renderer.render(0.0);
  const LampShadows& lamps = *renderer.lampShadows();
  EXPECT_EQ(lamps.layout().firstSlot[0], -1);  // sees nothing: no slot
  EXPECT_GE(lamps.layout().firstSlot[1], 0);
  for (const LampView& v : lamps.views()) {
    EXPECT_TRUE(finite(v.clipFromWorld));
    EXPECT_TRUE(std::isfinite(v.texelPerDistance));
  }
  const LampSamples samples = pass.run();
  rays.update(renderer.frame());
  const std::vector<std::uint64_t> truth = rays.traceLampShadows(samples, lamps.lamps());
  const LampFrameMetrics m = measureLamps(samples, truth, lamps.lamps(), lamps.layout(), lamps.views());
  EXPECT_EQ(m.perLamp[0].receivers, 0);
  EXPECT_GT(m.perLamp[1].receivers, 1000);
  EXPECT_EQ(m.perLamp[1].served, m.perLamp[1].receivers);
  EXPECT_TRUE(std::isfinite(m.total.mismatch()));
  EXPECT_TRUE(std::isfinite(m.total.texelsPerPixelP50));
  EXPECT_LT(m.perLamp[1].mismatch(), 0.05);
}

}  // namespace
}  // namespace shadowfit

namespace shadowfit {
namespace {

// The lamps' mismatch split by N.L toward each lamp, by hand: a lamp 1 m above the origin; a
// receiver under it (N.L 1) and one 10 m away (N.L 0.1, grazed), both mismatched, one more grazed
// and right; no slots (the test's own lit bits).
TEST(LampMetrics, SplitsTheMismatchByTheLampsAngleByHand) {
  Light lamp;
  lamp.type = LightType::Point;
  lamp.wsPosition = {0.0f, 1.0f, 0.0f};
  LampSamples s;
  s.width = 3;
  s.height = 1;
  s.position = {{0.0f, 0.0f, 0.0f, 1.0f}, {10.0f, 0.0f, 0.0f, 1.0f}, {-10.0f, 0.0f, 0.0f, 1.0f}};
  s.normal.assign(3, glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
  s.receives = {1u, 1u, 1u};
  s.lit = {1u, 0u, 1u};
  const std::vector<std::uint64_t> truth = {0u, 1u, 1u};  // 0 false-lit, 1 false-shadow, 2 right
  LampLayout layout;
  finishFaceSlots(layout, 1);
  const std::vector<Light> lamps = {lamp};
  const LampFrameMetrics m = measureLamps(s, truth, lamps, layout, {});
  EXPECT_EQ(m.total.receivers, 3);
  EXPECT_EQ(m.total.grazing, 2);
  EXPECT_EQ(m.total.grazingErrors, 1);
  EXPECT_DOUBLE_EQ(m.total.grazingMismatch(), 0.5);
  EXPECT_DOUBLE_EQ(m.total.steepMismatch(), 1.0);
  EXPECT_DOUBLE_EQ(m.total.grazingShare(), 2.0 / 3.0);
  const LampFrameMetrics frames[] = {m, m};
  EXPECT_EQ(averageLampFrames(frames).total.grazingErrors, 2);
}

}  // namespace
}  // namespace shadowfit
