// Timing plumbing, not speed: the query ring never reads a result before the GPU has it (it
// skips a frame instead of waiting), and `shadowfit bench` writes its JSON with ratios computed
// from paired frames.
#include "render/renderer.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>

namespace shadowfit {
namespace {

TEST(PassTimers, RingReadsOnlyAvailableResultsAndSkipsInsteadOfWaiting) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  RenderSettings settings;
  settings.width = 160;
  settings.height = 90;
  settings.fit.shadowResolution = 512;
  settings.fit.technique = FitTechnique::ShadowedPixels;
  Renderer renderer(scene, settings);
  std::vector<PassTimes> collected;
  for (int f = 0; f < 12; ++f) {
    renderer.render(0.5 * f);
    for (PassTimes& t : renderer.timers().collect()) collected.push_back(t);
  }
  for (PassTimes& t : renderer.timers().drain()) collected.push_back(t);
  EXPECT_EQ(renderer.timers().prematureReads(), 0u);
  EXPECT_EQ(collected.size() + renderer.timers().framesUntimed(), 12u);
  EXPECT_GE(collected.size(), 8u);
  for (std::size_t i = 1; i < collected.size(); ++i) EXPECT_GT(collected[i].frame, collected[i - 1].frame);
  for (const PassTimes& t : collected) {
    for (Pass p : {Pass::Animate, Pass::Coarse, Pass::PrePass, Pass::Reduce, Pass::Shadow, Pass::Shading})
      EXPECT_TRUE(t.ms[static_cast<std::size_t>(p)].has_value()) << toString(p);
    EXPECT_GT(t.gpuTotalMs(), 0.0);
  }
  // A one-frame ring that is never collected cannot reuse its slot: later frames go untimed
  // rather than wait for the GPU.
  PassTimers ring(1);
  for (int f = 0; f < 3; ++f) {
    ring.beginFrame();
    ring.begin(Pass::Shadow);
    glFlush();
    ring.end(Pass::Shadow);
    ring.endFrame();
  }
  EXPECT_EQ(ring.framesUntimed(), 2u);
  EXPECT_EQ(ring.drain().size(), 1u);
  EXPECT_EQ(ring.prematureReads(), 0u);
}

nlohmann::json runBench(const std::vector<std::string>& extra) {
  const std::string folder = test::makeTempFolder("bench");
  std::vector<std::string> args = {"bench", "--size", "160x90", "--frames", "4", "--warmup", "1", "--shadow-res",
                                   "512", "--json", folder + "/bench.json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const test::CommandResult r = test::runShadowfit(args);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(folder + "/bench.json");
  return nlohmann::json::parse(in);
}

TEST(Bench, Table31JsonHasPassesFramesAndPairedRatios) {
  const nlohmann::json j = runBench({"--table", "3-1"});
  EXPECT_EQ(j.at("scene"), "default");
  EXPECT_EQ(j.at("frames"), 4);
  ASSERT_EQ(j.at("configs").size(), 5u);
  EXPECT_EQ(j["configs"][0].at("technique"), "basic");
  EXPECT_EQ(j["configs"][1].at("technique"), "fit-visible");
  EXPECT_EQ(j["configs"][2].at("technique"), "fit-shadowed");
  EXPECT_EQ(j["configs"][2].at("keep_test"), "min-map");
  EXPECT_EQ(j["configs"][3].at("technique"), "fit-shadowed");  // the keep test as it was, paired
  EXPECT_EQ(j["configs"][3].at("keep_test"), "nine");
  EXPECT_EQ(j["configs"][4].at("technique"), "fit-counted");
  EXPECT_FALSE(j["configs"][4].at("passes").contains("coarse"));  // no S' pass
  EXPECT_TRUE(j["configs"][1].at("passes").contains("reduce+fit"));
  EXPECT_TRUE(j["configs"][2].at("passes").contains("coarse"));
  EXPECT_FALSE(j["configs"][0].at("passes").contains("reduce+fit"));
  const std::vector<double> first = j["configs"][0]["per_frame"]["frame_ms"].get<std::vector<double>>();
  for (const nlohmann::json& c : j["configs"]) {
    for (const char* key : {"frame_ms", "cpu_ms"}) {
      EXPECT_GT(c.at(key).at("median").get<double>(), 0.0) << key;
      EXPECT_GE(c.at(key).at("p95").get<double>(), c.at(key).at("median").get<double>()) << key;
    }
    const std::vector<double> frames = c["per_frame"]["frame_ms"].get<std::vector<double>>();
    std::vector<double> ratios = c["per_frame"]["ratio_to_first"].get<std::vector<double>>();
    ASSERT_EQ(frames.size(), 4u);
    ASSERT_EQ(ratios.size(), 4u);
    for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_NEAR(ratios[i], frames[i] / first[i], 1e-9);
    std::sort(ratios.begin(), ratios.end());
    EXPECT_NEAR(c.at("ratio_to_first").get<double>(), 0.5 * (ratios[1] + ratios[2]), 1e-9);  // median of 4
  }
  EXPECT_DOUBLE_EQ(j["configs"][0].at("ratio_to_first").get<double>(), 1.0);
  const nlohmann::json& efficiency = j.at("reduction_efficiency");
  EXPECT_GT(efficiency.at("reduce_gb_per_s").get<double>(), 0.0);
  EXPECT_GT(efficiency.at("copy_gb_per_s").get<double>(), 0.0);
  EXPECT_NEAR(efficiency.at("ratio").get<double>(),
              efficiency.at("reduce_gb_per_s").get<double>() / efficiency.at("copy_gb_per_s").get<double>(), 1e-9);
}

TEST(Bench, Table41RunsTheCpuAndGpuReductions) {
  const nlohmann::json j = runBench({"--table", "4-1"});
  ASSERT_EQ(j.at("configs").size(), 4u);
  EXPECT_NE(j["configs"][1].at("name").get<std::string>().find("CPU"), std::string::npos);
  EXPECT_NE(j["configs"][2].at("name").get<std::string>().find("GPU"), std::string::npos);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_TRUE(j["configs"][k].at("passes").contains("reduce+fit")) << k;
}

}  // namespace
}  // namespace shadowfit

namespace shadowfit {
namespace {

TEST(Bench, SweepWritesOneSeriesPerConfigurationAndAPlotEach) {
  const std::string folder = test::makeTempFolder("sweep");
  const test::CommandResult r =
      test::runShadowfit({"bench", "--sweep", "shadow-res", "--techniques", "basic@512,fit-visible@512", "--size", "96x54",
                          "--frames", "1", "--warmup", "0", "--json", folder + "/sweep.json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(folder + "/sweep.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("sweep"), "shadow-res");
  EXPECT_EQ(j.at("values"), nlohmann::json::array({"1024^2", "2048^2", "4096^2", "8192^2"}));
  ASSERT_EQ(j.at("configs").size(), 2u);
  for (const nlohmann::json& c : j["configs"]) {
    EXPECT_EQ(c.at("frame_ms").size(), 4u);
    EXPECT_EQ(c.at("passes").at("shadow").size(), 4u);
    const std::string plot = folder + "/" + c.at("plot").get<std::string>();
    std::ifstream svg(plot);
    std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("<svg"), std::string::npos) << plot;
    EXPECT_NE(text.find("<polyline"), std::string::npos) << plot;
  }
  EXPECT_EQ(j["configs"][0].at("name"), "basic");
  EXPECT_TRUE(j["configs"][1].at("passes").contains("reduce+fit"));
}

// --json is checked before the run, not after minutes of measuring.
TEST(Bench, AnUnwritableJsonPathFailsBeforeMeasuring) {
  for (const char* path : {"/dev/full", "/proc/no-such-folder/bench.json"}) {
    const test::CommandResult r = test::runShadowfit({"bench", "--frames", "100000", "--json", path});
    EXPECT_EQ(r.exitCode, 1) << path << ": " << r.err;
    EXPECT_NE(r.err.find(path == std::string("/dev/full") ? "not a regular file" : "cannot create"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;  // no table: nothing was measured
  }
}

}  // namespace
}  // namespace shadowfit
