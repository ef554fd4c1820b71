// A small fixed compare (sun, spot and point; one layer and four; fit-visible, fit-shadowed, csm,
// fit-counted and basic, point-sampled and filtered) whose metrics must equal those recorded in
// tests/data/metrics_recorded.json: a refactor of the fitter changes no measured figure.
// llvmpipe renders deterministically; numbers are held to a relative 1e-9, but for the filtered
// entries' factor and edge MAE: the filters' footprint no longer reads past a layer's edge (the
// reshape's one intended change; docs/guide/engine.md), which moved them by -0.20% to
// +0.02% (spot and sun fit-shadowed@4x256/pcf3) and no thresholded figure at all. Those two are
// held to a relative 0.5%.
// Recorded again (issue 26) when the camera's near plane and the truth's ray-offset floor became
// relative to the scene's size: every mismatch moved by one pixel or less (at most +0.034 points,
// point fit-shadowed@256), served shares by at most 2.4 points (sun fit-shadowed@512) and texel
// densities by at most 4.5% (sun fit-shadowed@512's p50).
// Recorded again (issue 29) when fit-shadowed's keep test began comparing S' against the
// receiver's plane (KeepPlane::Receiver): only fit-shadowed's entries moved (192x108, 2 frames):
// point fit-shadowed@256 4.13% -> 1.98% (served 96.9% -> 58.9%), spot fit-shadowed@512 0.496% ->
// 0.402%, spot @4x256/pcf3 0.348% -> 0.322%; the sun's two by a few pixels the other way
// (@512 1.100% -> 1.116%, @4x256/pcf3 0.345% -> 0.356%).
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace shadowfit {
namespace {

const char* techniquesFor(const std::string& light) {
  if (light == "point") return "basic@256,fit-visible@256,fit-shadowed@256,fit-shadowed@256/pcf3";
  return "basic@512/pcf3,fit-visible@512,fit-visible@4x256,fit-shadowed@512,fit-shadowed@4x256/pcf3,csm@4x256,"
         "fit-counted@512,fit-counted@4x256";
}

nlohmann::json recorded() {
  std::ifstream in(std::filesystem::path(SHADOWFIT_SOURCE_DIR) / "tests" / "data" / "metrics_recorded.json");
  EXPECT_TRUE(in) << "no tests/data/metrics_recorded.json";
  return nlohmann::json::parse(in);
}

class MetricsUnchanged : public ::testing::TestWithParam<std::string> {};

TEST_P(MetricsUnchanged, EqualTheRecordedCompare) {
  const std::string light = GetParam();
  const nlohmann::json expected = recorded().at("runs").at(light);
  const std::string out = test::makeTempFolder("unchanged-" + light);
  const test::CommandResult r = test::runShadowfit({"compare", "--size", "192x108", "--frames", "2", "--fps", "0.5", "--time",
                                                    "4", "--light", light, "--techniques", techniquesFor(light), "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json measured = nlohmann::json::parse(in);
  ASSERT_EQ(measured.at("techniques").size(), expected.size());
  for (const nlohmann::json& t : measured.at("techniques")) {
    const std::string name = t.at("name");
    ASSERT_TRUE(expected.contains(name)) << name;
    for (const auto& [key, value] : expected.at(name).items()) {
      const double want = value.get<double>(), got = t.at(key).get<double>();
      const bool filteredFactor = name.find('/') != std::string::npos && (key == "factor_mae" || key == "edge_mae");
      const double tolerance = filteredFactor ? 5e-3 * std::abs(want) : 1e-9 * std::max(1.0, std::abs(want));
      EXPECT_LE(std::abs(got - want), tolerance) << light << " " << name << " " << key << ": " << want << " -> " << got;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Lights, MetricsUnchanged, ::testing::Values("sun", "spot", "point"));

}  // namespace
}  // namespace shadowfit
