// `shadowfit compare` end to end: the JSON schema, bad technique lists, and the HTML report as a
// browser shows it (Debian's headless Chromium).
#include "report/worst_stretch.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <webp/demux.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace shadowfit {
namespace {

// One small compare run shared by the tests of this file.
const std::string& compareFolder() {
  static const std::string folder = [] {
    const std::string out = test::makeTempFolder("compare");
    const test::CommandResult r = test::runShadowfit({"compare", "--size", "256x144", "--frames", "2", "--fps", "1",
                                                      "--time", "11", "--techniques", "basic@512,basic@2048", "--out", out});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("report.html"), std::string::npos) << r.out;
    return out;
  }();
  return folder;
}

void expectTechniqueFields(const nlohmann::json& t) {
  for (const char* key : {"name", "technique", "filter"}) EXPECT_TRUE(t.at(key).is_string()) << key;
  EXPECT_TRUE(t.at("shadow_res").is_number_integer());
  EXPECT_TRUE(t.at("receivers").is_number_integer());
  EXPECT_GT(t.at("receivers").get<long>(), 0);
  for (const char* key : {"mismatch", "false_lit", "false_shadow", "undersampled", "served", "factor_mae", "edge_mae",
                          "temporal_flips"}) {
    const double v = t.at(key).get<double>();
    EXPECT_GE(v, 0.0) << key;
    EXPECT_LE(v, 1.0) << key;
  }
  EXPECT_NEAR(t.at("mismatch").get<double>(), t.at("false_lit").get<double>() + t.at("false_shadow").get<double>(), 1e-12);
  EXPECT_GT(t.at("texels_per_pixel_p05").get<double>(), 0.0);
  EXPECT_GE(t.at("texels_per_pixel_p50").get<double>(), t.at("texels_per_pixel_p05").get<double>());
}

TEST(Compare, WritesMetricsJsonWithTheDocumentedSchema) {
  std::ifstream in(compareFolder() + "/metrics.json");
  ASSERT_TRUE(in) << "no metrics.json";
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("scene"), "default");
  EXPECT_EQ(j.at("light"), "sun");
  EXPECT_EQ(j.at("size"), nlohmann::json::array({256, 144}));
  EXPECT_EQ(j.at("frames"), 2);
  ASSERT_EQ(j.at("techniques").size(), 2u);
  const nlohmann::json& low = j["techniques"][0];
  const nlohmann::json& high = j["techniques"][1];
  EXPECT_EQ(low.at("name"), "basic@512");
  EXPECT_EQ(low.at("technique"), "basic");
  EXPECT_EQ(low.at("shadow_res"), 512);
  EXPECT_EQ(low.at("filter"), "point");
  for (const nlohmann::json& t : j["techniques"]) {
    expectTechniqueFields(t);
    ASSERT_EQ(t.at("per_frame").size(), 2u);
    for (const nlohmann::json& f : t["per_frame"]) expectTechniqueFields(f);
    for (const auto& [kind, file] : t.at("images").items())
      EXPECT_TRUE(std::filesystem::exists(compareFolder() + "/" + file.get<std::string>())) << file;
  }
  EXPECT_GT(low.at("mismatch").get<double>(), high.at("mismatch").get<double>());
  EXPECT_EQ(low.at("receivers"), high.at("receivers"));
}

TEST(Compare, SetsStateTheirLayersBudgetWorstFrameAndLayout) {
  const std::string out = test::makeTempFolder("compare-sets");
  const test::CommandResult r = test::runShadowfit({"compare", "--size", "192x108", "--frames", "2", "--fps", "1",
                                                    "--time", "5", "--techniques", "basic@512,fit-shadowed@4x256",
                                                    "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& single = j["techniques"][0];
  const nlohmann::json& set = j["techniques"][1];
  EXPECT_EQ(single.at("partitions"), 1);
  EXPECT_EQ(set.at("partitions"), 4);
  EXPECT_EQ(set.at("shadow_res"), 256);
  EXPECT_EQ(set.at("texel_budget"), single.at("texel_budget")) << "4 x 256^2 = 1 x 512^2";
  for (const nlohmann::json& t : j["techniques"]) {
    double worst = 0.0;
    int above = 0;
    for (const nlohmann::json& f : t.at("per_frame")) {
      worst = std::max(worst, f.at("mismatch").get<double>());
      above += f.at("mismatch").get<double>() > 0.001 ? 1 : 0;
    }
    EXPECT_EQ(t.at("worst_frame_mismatch").get<double>(), worst);
    EXPECT_EQ(t.at("frames_above_0.1pct").get<int>(), above);
  }
  for (const nlohmann::json& f : set.at("per_frame"))
    EXPECT_TRUE(f.at("layout") == "depth" || f.at("layout") == "tiles") << f;
  EXPECT_FALSE(single["per_frame"][0].contains("layout"));
  EXPECT_TRUE(std::filesystem::exists(out + "/fit-shadowed-4x256/layers.png"));
}

TEST(WorstStretch, KeepsTheWindowWithTheMostFlipsThenTheMostErrors) {
  auto run = [](const std::vector<std::pair<int, int>>& flipsAndErrors, std::size_t length) {
    WorstStretch stretch(length);
    for (std::size_t i = 0; i < flipsAndErrors.size(); ++i)
      stretch.add({i, flipsAndErrors[i].first, flipsAndErrors[i].second, {}});
    return std::pair{stretch.frames().front().index, stretch.frames().back().index};
  };
  EXPECT_EQ(run({{0, 0}, {5, 0}, {6, 0}, {0, 0}, {1, 0}}, 2), (std::pair<std::size_t, std::size_t>{1, 2}));
  EXPECT_EQ(run({{1, 0}, {1, 0}, {1, 9}, {1, 0}}, 2), (std::pair<std::size_t, std::size_t>{1, 2}));  // ties: errors
  EXPECT_EQ(run({{9, 0}, {0, 0}, {0, 0}}, 2), (std::pair<std::size_t, std::size_t>{0, 1}));  // a full window, not the first frame alone
  EXPECT_EQ(run({{0, 0}, {0, 0}}, 5), (std::pair<std::size_t, std::size_t>{0, 1}));  // shorter runs: all of it
}

// An animated WebP's frames as RGBA, decoded with libwebpdemux; empty if unreadable.
struct Animation {
  int width = 0, height = 0;
  std::vector<std::vector<std::uint8_t>> frames;
};
Animation decodeWebp(const std::string& path) {
  const std::vector<char> bytes = test::readFileBytes(path);
  WebPData data{reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()};
  WebPAnimDecoderOptions options;
  WebPAnimDecoderOptionsInit(&options);
  options.color_mode = MODE_RGBA;
  Animation out;
  WebPAnimDecoder* decoder = WebPAnimDecoderNew(&data, &options);
  if (!decoder) return out;
  WebPAnimInfo info;
  WebPAnimDecoderGetInfo(decoder, &info);
  out.width = static_cast<int>(info.canvas_width);
  out.height = static_cast<int>(info.canvas_height);
  while (WebPAnimDecoderHasMoreFrames(decoder)) {
    std::uint8_t* rgba = nullptr;
    int timestamp = 0;
    if (!WebPAnimDecoderGetNext(decoder, &rgba, &timestamp)) break;
    out.frames.emplace_back(rgba, rgba + 4 * static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
  }
  WebPAnimDecoderDelete(decoder);
  return out;
}

long yellowPixels(const std::vector<std::uint8_t>& rgba) {
  long n = 0;
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) n += rgba[i] == 255 && rgba[i + 1] == 210 && rgba[i + 2] == 0 ? 1 : 0;
  return n;
}

// On the moving path, a free crop shimmers and a snapped one far less; the report animates the
// stretch with the flips marked, and its per-frame figures say how much was comparable.
TEST(Compare, MeasuresFlipsOnAMovingCameraAndAnimatesTheStretch) {
  const std::string out = test::makeTempFolder("compare-flips");
  const test::CommandResult r = test::runShadowfit({"compare", "--size", "256x144", "--frames", "4", "--fps", "30",
                                                    "--time", "4", "--techniques",
                                                    "basic@1024,fit-visible@1024+nosnap,fit-visible@1024+snap", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("stretch_frames"), nlohmann::json::array({0, 3}));  // fewer frames than a second: all of them
  const nlohmann::json& free = j["techniques"][1];
  const nlohmann::json& snapped = j["techniques"][2];
  EXPECT_EQ(snapped.at("name"), "fit-visible@1024+snap");
  EXPECT_EQ(free["per_frame"][0].at("temporal_comparable"), 0.0);  // no frame before the first
  for (std::size_t f = 1; f < 4; ++f) EXPECT_GT(free["per_frame"][f].at("temporal_comparable").get<double>(), 0.8) << f;
  EXPECT_GT(free.at("temporal_flips").get<double>(), 0.0);
  EXPECT_LT(snapped.at("temporal_flips").get<double>(), 0.5 * free.at("temporal_flips").get<double>());
  // Each animation: every frame of the stretch, the error map's size, flips in yellow exactly
  // where the technique flipped.
  for (const nlohmann::json& t : j["techniques"]) {
    const Animation a = decodeWebp(out + "/" + t.at("images").at("stretch").get<std::string>());
    ASSERT_EQ(a.frames.size(), 4u) << t.at("name");
    EXPECT_EQ(a.width, 256);
    EXPECT_EQ(a.height, 144);
    EXPECT_EQ(yellowPixels(a.frames[0]), 0) << t.at("name");
    long yellow = 0;
    for (const auto& frame : a.frames) yellow += yellowPixels(frame);
    EXPECT_EQ(yellow > 0, t.at("temporal_flips").get<double>() > 0.0) << t.at("name");
  }
}

// Ctrl-C between frames: the frames measured so far are written, marked partial, exit 130.
TEST(Compare, AnInterruptedRunWritesTheFramesMeasuredSoFar) {
  const std::string out = test::makeTempFolder("compare-interrupted");
  EXPECT_EQ(test::runShadowfitInterrupted({"compare", "--size", "96x54", "--frames", "100000", "--techniques", "basic@256", "--out", out}, 5),
            130);
  std::ifstream in(out + "/metrics.json");
  ASSERT_TRUE(in) << "nothing written";
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("partial"), true);
  EXPECT_GE(j.at("frames").get<int>(), 1);
  EXPECT_LT(j.at("frames").get<int>(), 100000);
  EXPECT_EQ(j["techniques"][0]["per_frame"].size(), j.at("frames").get<std::size_t>());
  EXPECT_TRUE(std::filesystem::exists(out + "/report.html"));
}

// A rerun into the same folder leaves only its own files: the earlier run's are cleared.
TEST(Compare, ARerunClearsTheEarlierRunsFiles) {
  const std::string out = test::makeTempFolder("compare-rerun");
  for (const char* techniques : {"basic@256,basic@512", "basic@512"}) {
    const test::CommandResult r = test::runShadowfit({"compare", "--size", "96x54", "--techniques", techniques, "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(out + "/basic-256")) << "the earlier run's technique folder is still there";
  EXPECT_TRUE(std::filesystem::exists(out + "/basic-512/frame.png"));
  // A metrics.json that is not one of ours: refused, left alone.
  const std::string foreign = test::makeTempFolder("compare-foreign");
  std::ofstream(foreign + "/metrics.json") << "{\"mine\": 1}\n";
  const test::CommandResult r = test::runShadowfit({"compare", "--size", "96x54", "--techniques", "basic@256", "--out", foreign});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("did not write"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(foreign + "/metrics.json"));
}

// A metrics.json is data, not orders: a rerun removes only names compare writes, inside --out.
// Image paths that climb out (or are absolute) delete nothing; a technique name that is no entry
// (".." would name the folder above) makes the file foreign: refused, nothing removed.
TEST(Compare, ARerunNeverDeletesOutsideItsOutputFolder) {
  const std::string root = test::makeTempFolder("compare-hostile");
  const std::string out = root + "/out", victim = root + "/victim.txt", absoluteVictim = root + "/absolute.png";
  std::filesystem::create_directories(out + "/basic-256");
  for (const std::string& file : {victim, absoluteVictim, root + "/frame.png", out + "/basic-256/notes.txt"})
    std::ofstream(file) << "keep me\n";
  std::ofstream(out + "/metrics.json")
      << R"({"techniques": [{"name": "basic@256", "images": {"frame": "../victim.txt", "crop": ")" << absoluteVictim
      << R"(", "error": "basic-256/notes.txt"}}]})";
  const test::CommandResult r = test::runShadowfit({"compare", "--size", "96x54", "--techniques", "basic@256", "--out", out});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(victim));
  EXPECT_TRUE(std::filesystem::exists(absoluteVictim));
  EXPECT_TRUE(std::filesystem::exists(out + "/basic-256/notes.txt")) << "not a name compare writes";
  EXPECT_TRUE(std::filesystem::exists(out + "/basic-256/frame.png"));

  std::ofstream(out + "/metrics.json") << R"({"techniques": [{"name": "..", "images": {}}]})";
  const test::CommandResult dots = test::runShadowfit({"compare", "--size", "96x54", "--techniques", "basic@256", "--out", out});
  EXPECT_EQ(dots.exitCode, 1) << dots.err;
  EXPECT_NE(dots.err.find("did not write"), std::string::npos) << dots.err;
  EXPECT_TRUE(std::filesystem::exists(root + "/frame.png")) << "the folder above --out was cleared";
  EXPECT_TRUE(std::filesystem::exists(out + "/basic-256/frame.png")) << "a refused run removed files";
}

// A camera that sees no receiver (looking up into the sky) measures nothing: not a perfect score.
// The outputs are written, flagged, and the exit status (3) tells it from success.
TEST(Compare, TooFewReceiversAreFlaggedNotAPerfectScore) {
  const std::string out = test::makeTempFolder("compare-empty");
  const test::CommandResult r = test::runShadowfit({"compare", "--size", "96x54", "--camera", "0,500,0:0,600,0.1",
                                                    "--techniques", "basic@256,fit-shadowed@256", "--out", out});
  EXPECT_EQ(r.exitCode, 3) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("only 0 receivers"), std::string::npos) << r.err;
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("too_few_receivers").get<bool>());
  EXPECT_EQ(j.at("min_receivers").get<long>(), 6);  // 0.1% of 96 x 54, rounded up
  for (const nlohmann::json& t : j.at("techniques")) EXPECT_EQ(t.at("receivers").get<long>(), 0);
  // An ordinary run carries the minimum and no flag.
  std::ifstream ordinary(compareFolder() + "/metrics.json");
  const nlohmann::json k = nlohmann::json::parse(ordinary);
  EXPECT_FALSE(k.contains("too_few_receivers"));
  EXPECT_LT(k.at("min_receivers").get<long>(), k["techniques"][0].at("receivers").get<long>());
}

TEST(Compare, BadTechniqueListsExitTwoNamingTheEntry) {
  for (const char* list : {"basic@7", "fancy@1024", "basic@1024/pcf99", "basic", "basic@1024,basic@1024", "",
                           "basic@1024+snap+snap", "basic@1024+wobbly", "basic@1024/point,basic@1024", "basic@01024"}) {
    const test::CommandResult r = test::runShadowfit({"compare", "--techniques", list, "--out", "/tmp/unused"});
    EXPECT_EQ(r.exitCode, 2) << list << ": " << r.err;
    EXPECT_NE(r.err.find("--techniques"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST(Compare, ReportLoadsInHeadlessChromiumAndShowsTheImages) {
  const std::string folder = compareFolder();
  const std::string shot = folder + "/screenshot.png";
  const std::string profile = test::makeTempFolder("chromium-profile");
  ASSERT_EQ(std::system("command -v chromium >/dev/null 2>&1"), 0)
      << "chromium is missing: scripts/bootstrap.sh test installs it (Debian package chromium)";
  const std::string command =
      "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
      "--disable-background-networking --disable-component-update --disable-sync --hide-scrollbars "
      "--user-data-dir='" + profile + "' --window-size=1200,1800 --screenshot='" + shot + "' 'file://" + folder +
      "/report.html' >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const test::RgbImage page = test::readRgb(shot);
  ASSERT_GT(page.width, 0) << "no screenshot";
  const int w = page.width, h = page.height;
  const unsigned char* pixels = page.pixels.data();
  // The rendered frames' sky (the renderer's clear colour, sRGB ~ (188, 206, 231)) appears only
  // if the images loaded; the page itself has none of it.
  long sky = 0, nonBackground = 0;
  for (long i = 0; i < static_cast<long>(w) * h; ++i) {
    const unsigned char* p = pixels + 3 * i;
    sky += (std::abs(p[0] - 188) < 10 && std::abs(p[1] - 206) < 10 && std::abs(p[2] - 231) < 10) ? 1 : 0;
    nonBackground += (p[0] < 240 || p[1] < 240 || p[2] < 240) ? 1 : 0;
  }
  EXPECT_GT(sky, 5000) << "the report's images did not show";
  EXPECT_GT(nonBackground, static_cast<long>(w) * h / 10) << "the page looks blank";
  std::filesystem::remove_all(profile);
}

// compare --suite: every fixed view runs into its own folder with the techniques its light can
// serve (csm has no point-light form: left out there, named on stderr), suite.json summarises
// them all, and the options a suite fixes are refused.
TEST(CompareSuite, RunsEveryViewIntoItsFolderAndSummarisesThem) {
  const std::string out = test::makeTempFolder("compare-suite");
  const test::CommandResult r = test::runShadowfit(
      {"compare", "--suite", "--size", "96x54", "--frames", "1", "--techniques", "basic@256,csm@2x256", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("point leaves out csm@2x256"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("suite summary over 8 views"), std::string::npos) << r.out;
  std::ifstream in(out + "/suite.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  const std::vector<std::string> views = {"path", "walker", "box", "smooth", "point", "spot", "atrium-deep", "atrium-gallery"};
  ASSERT_EQ(j.at("views").size(), views.size());
  for (std::size_t v = 0; v < views.size(); ++v) {
    const nlohmann::json& view = j["views"][v];
    SCOPED_TRACE(views[v]);
    EXPECT_EQ(view.at("name"), views[v]);
    EXPECT_EQ(view.at("frames"), 1);
    EXPECT_TRUE(std::filesystem::exists(out + "/" + views[v] + "/metrics.json"));
    ASSERT_EQ(view.at("techniques").size(), views[v] == "point" ? 1u : 2u);
    for (const nlohmann::json& t : view["techniques"]) {
      const double mismatch = t.at("mismatch").get<double>();
      EXPECT_GE(mismatch, 0.0);
      EXPECT_LE(mismatch, t.at("worst_frame").get<double>());
    }
  }
  EXPECT_EQ(j["views"][4].at("light"), "point");
  EXPECT_EQ(j["views"][3].at("scene"), "smooth");
  EXPECT_EQ(j["views"][6].at("scene"), "atrium");
  for (const auto& [fixed, value] : {std::pair{"--scene", "box"}, std::pair{"--light", "spot"}, std::pair{"--time", "1"}}) {
    const test::CommandResult refused = test::runShadowfit({"compare", "--suite", fixed, value, "--out", out});
    EXPECT_EQ(refused.exitCode, 2) << fixed;
    EXPECT_NE(refused.err.find(std::string("--suite: sets each view's own ") + fixed), std::string::npos) << refused.err;
  }
}

}  // namespace
}  // namespace shadowfit
