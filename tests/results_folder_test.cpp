// compare's --out holds one run (cli/results_folder.hpp): a link where compare writes a folder is
// replaced, never followed; a rerun that fails leaves the earlier results byte for byte; an
// interrupted suite rerun leaves one run's views under a suite.json describing them.
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace shadowfit {
namespace {

namespace fs = std::filesystem;

// Every file under `folder` (links not followed) with its bytes.
std::map<std::string, std::vector<char>> tree(const std::string& folder) {
  std::map<std::string, std::vector<char>> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder))
    if (e.is_regular_file() && !e.is_symlink()) files[fs::relative(e.path(), folder).string()] = test::readFileBytes(e.path().string());
  return files;
}

// A victim folder elsewhere, with a file of a name compare writes, linked into --out as `link`.
std::string linkVictim(const std::string& root, const std::string& out, const std::string& link) {
  const std::string victim = root + "/victim-" + link;
  fs::create_directories(victim);
  std::ofstream(victim + "/error.png") << "keep\n";
  std::ofstream(victim + "/metrics.json") << "keep\n";
  fs::create_directories(out);
  fs::create_directory_symlink(victim, out + "/" + link);
  return victim;
}

void expectUntouched(const std::string& victim, const std::string& out, const std::string& link) {
  const std::map<std::string, std::vector<char>> files = tree(victim);
  EXPECT_EQ(files.size(), 2u) << victim << ": compare wrote into a linked folder";
  for (const auto& [name, bytes] : files) EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "keep\n") << name;
  EXPECT_FALSE(fs::is_symlink(out + "/" + link)) << link << ": the link is still there";
  EXPECT_TRUE(fs::is_directory(out + "/" + link)) << link;
}

TEST(ResultsFolder, ALinkedFolderInsideOutIsReplacedNeverFollowed) {
  const std::string root = test::makeTempFolder("results-linked");
  const std::string sun = root + "/sun", lamps = root + "/lamps", suite = root + "/suite";
  const std::string sunVictim = linkVictim(root, sun, "fit-shadowed-256");
  test::CommandResult r = test::runShadowfit({"compare", "--size", "96x54", "--techniques", "fit-shadowed@256", "--out", sun});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  expectUntouched(sunVictim, sun, "fit-shadowed-256");

  const std::string lampVictim = linkVictim(root, lamps, "atlas-256");
  r = test::runShadowfit({"compare", "--lights", "1", "--size", "64x36", "--lamp-techniques", "atlas@256", "--out", lamps});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  expectUntouched(lampVictim, lamps, "atlas-256");

  // A suite view's folder, linked after an earlier suite wrote suite.json (so the rerun retires it).
  const std::string viewVictim = linkVictim(root, suite, "path");
  std::ofstream(suite + "/suite.json") << "{}\n";
  r = test::runShadowfit({"compare", "--suite", "--size", "96x54", "--frames", "1", "--techniques", "basic@256", "--out", suite});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  expectUntouched(viewVictim, suite, "path");
  EXPECT_TRUE(fs::exists(suite + "/path/basic-256/frame.png"));
  for (const fs::directory_entry& e : fs::directory_iterator(suite))
    EXPECT_NE(e.path().filename().string().rfind(".shadowfit-", 0), 0u) << e.path() << " left behind";
}

// render, export and bench write files, each renamed over its target: a link there is replaced.
TEST(ResultsFolder, FileWritersReplaceALinkNeverWriteThroughIt) {
  const std::string root = test::makeTempFolder("results-file-links");
  const std::string victim = root + "/victim.txt";
  std::ofstream(victim) << "keep\n";
  fs::create_directories(root + "/render");
  const std::vector<std::pair<std::string, std::vector<std::string>>> runs = {
      {root + "/render/frame_0000.png", {"render", "--size", "64x36", "--frames", "1", "--out", root + "/render"}},
      {root + "/scene.glb", {"export", "--out", root + "/scene.glb"}},
      {root + "/bench.json",
       {"bench", "--size", "64x36", "--frames", "2", "--warmup", "1", "--techniques", "basic@256", "--json", root + "/bench.json"}}};
  for (const auto& [link, arguments] : runs) {
    fs::create_symlink(victim, link);
    const test::CommandResult r = test::runShadowfit(arguments);
    EXPECT_EQ(r.exitCode, 0) << arguments.front() << ": " << r.err;
    EXPECT_FALSE(fs::is_symlink(link)) << link;
    EXPECT_TRUE(fs::is_regular_file(link)) << link;
  }
  const std::vector<char> bytes = test::readFileBytes(victim);
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), "keep\n");
}

// The rerun's writes fail past 4 KiB a file (ulimit -f: a full disk's EFBIG, SIGXFSZ ignored):
// exit 1 naming the file, the earlier run's files as they were, nothing of the new run.
TEST(ResultsFolder, AFailedRerunLeavesTheEarlierResultsWhole) {
  const std::string out = test::makeTempFolder("results-failed");
  test::CommandResult r = test::runShadowfit({"compare", "--size", "96x54", "--techniques", "basic@256,fit-visible@256", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::map<std::string, std::vector<char>> before = tree(out);
  ASSERT_GE(before.size(), 10u);
  r = test::runShadowfit({"compare", "--size", "320x180", "--techniques", "basic@512", "--out", out},
                         {"bash", "-c", "ulimit -f 4; trap '' XFSZ; exec \"$0\" \"$@\""});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("keeps its earlier results"), std::string::npos) << r.err;
  EXPECT_TRUE(tree(out) == before) << "the failed rerun changed --out";
  for (const fs::directory_entry& e : fs::directory_iterator(out))
    EXPECT_NE(e.path().filename().string().rfind(".shadowfit-", 0), 0u) << e.path() << " left behind";
}

// A suite rerun stopped by Ctrl-C (whenever it lands): the folder holds exactly the views its
// suite.json lists, each with that many frames; partial when the rerun measured anything.
TEST(ResultsFolder, AnInterruptedSuiteRerunIsOneRunNotTwo) {
  const std::string out = test::makeTempFolder("results-suite");
  const test::CommandResult first =
      test::runShadowfit({"compare", "--suite", "--size", "96x54", "--frames", "1", "--techniques", "basic@256", "--out", out});
  ASSERT_EQ(first.exitCode, 0) << first.err;
  EXPECT_EQ(test::runShadowfitInterrupted({"compare", "--suite", "--size", "640x360", "--techniques", "basic@256", "--out", out}, 4), 130);
  std::ifstream in(out + "/suite.json");
  const nlohmann::json suite = nlohmann::json::parse(in);
  std::set<std::string> listed, present;
  for (const nlohmann::json& view : suite.at("views")) {
    const std::string name = view.at("name");
    listed.insert(name);
    std::ifstream metrics(out + "/" + name + "/metrics.json");
    ASSERT_TRUE(metrics) << name;
    EXPECT_EQ(nlohmann::json::parse(metrics).at("frames"), view.at("frames")) << name << ": from another run";
  }
  for (const fs::directory_entry& e : fs::directory_iterator(out))
    if (e.is_directory()) present.insert(e.path().filename().string());
  EXPECT_EQ(listed, present);
  if (!suite.value("partial", false)) {  // stopped before a frame was measured: the earlier suite, whole
    EXPECT_EQ(listed.size(), 6u);
    for (const nlohmann::json& view : suite.at("views")) EXPECT_EQ(view.at("frames"), 1) << view.at("name");
  }
}

}  // namespace
}  // namespace shadowfit
