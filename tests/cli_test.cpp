// The shadowfit command as a user meets it: help, version, usage errors (exit 2, one line naming
// the problem), failures (exit 1, one line) and the render job itself.
#include "cli/memory_budget.hpp"
#include "gl/gl_debug.hpp"
#include "gltf/gltf_builder.hpp"
#include "report/image.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace shadowfit {
namespace {

int lineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Cli, HelpAndVersionExitZero) {
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"--help"}, {"render", "--help"}, {"info", "--help"}, {"view", "--help"}, {"export", "--help"}}) {
    const test::CommandResult r = test::runShadowfit(args);
    EXPECT_EQ(r.exitCode, 0) << args.front() << ": " << r.err;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << r.out;
  }
  const test::CommandResult help = test::runShadowfit({"render", "--help"});
  for (const char* option : {"--scene", "--light", "--size", "--technique", "--lamp-technique", "--frames", "--fps", "--time", "--inset", "--out"})
    EXPECT_NE(help.out.find(option), std::string::npos) << option;
  const test::CommandResult version = test::runShadowfit({"--version"});
  EXPECT_EQ(version.exitCode, 0);
  EXPECT_EQ(version.out.rfind("shadowfit 0.", 0), 0u) << version.out;
}

TEST(Cli, BadOptionsExitTwoWithOneLineNamingThem) {
  struct Case {
    std::vector<std::string> args;
    std::string named;
  };
  std::vector<Case> cases = {
      {{"render", "--size", "0x5"}, "--size"},
      {{"render", "--size", "wide"}, "--size"},
      {{"render", "--technique", "basic@7"}, "'basic@7': the resolution must be a power of two in 64..16384, got '7'"},
      {{"render", "--technique", "basic@1000"}, "--technique"},
      {{"render", "--technique", "fit-shadowed"}, "'fit-shadowed': names no resolution: write fit-shadowed@2048"},
      {{"render", "--frames", "-1"}, "--frames"},
      {{"render", "--frames", "0"}, "--frames"},
      {{"render", "--fps", "0"}, "--fps"},
      {{"render", "--light", "moon"}, "--light"},
      {{"render", "--scene", "nowhere"}, "--scene"},
      {{"render", "--bogus"}, "--bogus"},
      {{"render", "--camera", "1,2:3"}, "--camera"},
      {{"render", "--camera", "1,1,1:1,1,1"}, "--camera"},
      {{"render", "--light-dir", "0,0,0"}, "--light-dir"},
      {{"render", "--light-dir", "1,nan,0"}, "--light-dir"},
      {{"render", "--technique", "basic@2048/pcf4"}, "unknown filter 'pcf4'"},
      {{"render", "--technique", "fit-all@2048"}, "unknown technique 'fit-all'"},
      {{"render", "--reduce", "gpu2"}, "--reduce"},
      {{"render", "--technique", "csm@9x1024"}, "the layer count K must be 1..8, got '9'"},
      {{"render", "--technique", "basic@4x1024"}, "--technique: 'basic@4x1024'"},
      {{"render", "--technique", "fit-visible@2x1024", "--reduce", "cpu"}, "--technique: 'fit-visible@2x1024'"},
      {{"compare", "--techniques", "basic@4x1024"}, "basic@4x1024"},
      {{"compare", "--techniques", "csm@9x1024"}, "csm@9x1024"},
      {{"compare", "--techniques", "csm@x1024"}, "csm@x1024"},
      {{"bench", "--reduce", "cpu", "--techniques", "fit-shadowed@4x512"}, "fit-shadowed@4x512"},
      {{"render", "--technique", "csm@4x1024+sideways"}, "unknown flag '+sideways' (flags: +snap, +nosnap, +warp, +coarse-auto, +coarse-always, +per-layer, +layered, +culled)"},
      {{"render", "--split-lambda", "2"}, "--split-lambda"},
      {{"bench", "--table", "5-1"}, "--table"},
      {{"bench", "--sweep", "colour"}, "--sweep"},
      {{"frobnicate"}, "frobnicate"},
      {{}, "subcommand"},
      {{"render", "--technique", "fit-visible@1024+snap+nosnap"}, "+snap and +nosnap contradict each other"},
      {{"render", "--size", "99999999x2"}, "too large"},
      {{"render", "--size", "16385x2"}, "too large"},
      {{"render", "--frames", "2.5"}, "expected an integer"},
      {{"render", "--technique", "csm@2.5x1024"}, "the layer count K must be 1..8, got '2.5'"},
      {{"render", "--tess", "0"}, "--tess"},
      {{"render", "--tess", "65"}, "--tess"},
      {{"render", "--tess", "pixel:9"}, "--tess"},
      {{"render", "--tess", "pixel:nan"}, "--tess"},
      {{"view", "--tess", "smooth"}, "--tess"},
      // A point light's faces are not culled, and look up nothing outside themselves.
      {{"render", "--light", "point", "--technique", "basic@512+culled"}, "--technique: 'basic@512+culled': +culled"},
      {{"compare", "--light", "point", "--techniques", "basic@512+culled"}, "'basic@512+culled': +culled"},
      {{"render", "--light", "point", "--technique", "fit-shadowed@1024", "--outside", "coarse"}, "outside its faces"},
      {{"render", "--camera", "1e30,0,0:0,0,0"}, "within +-1e6"},
      {{"render", "--frames", "1", "--frames", "2"}, "--frames: given more than once"},
      // A point light's partitions are per cube face: 1..4, and one for basic.
      {{"render", "--light", "point", "--technique", "fit-shadowed@6x512"}, "'fit-shadowed@6x512': a point light takes 1..4 partitions per cube face, got 6"},
      {{"compare", "--light", "point", "--techniques", "basic@2x512"}, "'basic@2x512': basic (the scene fit) has one layer per cube face"},
      // An empty path names nothing to write.
      {{"render", "--out", ""}, "--out"},
      {{"compare", "--out", ""}, "--out"},
      {{"export", "--out", ""}, "--out"},
      {{"bench", "--json", ""}, "--json"},
  };
  // Every floating-point option refuses NaN and infinities (CLI::Range let NaN through).
  const std::vector<std::pair<std::string, std::vector<std::string>>> floats = {
      {"render", {"--time", "--fps", "--bias-constant", "--bias-slope", "--normal-offset", "--split-lambda", "--partition-blend"}},
      {"compare", {"--time", "--fps", "--bias-constant", "--bias-slope", "--normal-offset"}},
      {"bench", {"--time", "--fps", "--bias-constant"}},
      {"export", {"--seconds", "--fps"}}};
  for (const auto& [command, options] : floats)
    for (const std::string& option : options)
      for (const char* value : {"nan", "inf", "-inf", "1e999"})
        cases.push_back({{command, option, value}, option});
  for (const Case& c : cases) {
    const test::CommandResult r = test::runShadowfit(c.args);
    EXPECT_EQ(r.exitCode, 2) << c.named << ": " << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << c.named << ": " << r.err;
    EXPECT_NE(r.err.find(c.named), std::string::npos) << c.named << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

// What the user typed comes back shortened and escaped: one readable line whatever it was.
TEST(Cli, OffendingTokensAreShortenedAndEscaped) {
  const test::CommandResult longToken = test::runShadowfit({"render", "--light", std::string(5000, 'm')});
  EXPECT_EQ(longToken.exitCode, 2);
  EXPECT_EQ(lineCount(longToken.err), 1);
  EXPECT_LT(longToken.err.size(), 300u) << longToken.err;
  EXPECT_NE(longToken.err.find("..."), std::string::npos) << longToken.err;
  const test::CommandResult control = test::runShadowfit({"render", "--scene", "a\nb\x1b[31mc"});
  EXPECT_EQ(control.exitCode, 2);
  EXPECT_EQ(lineCount(control.err), 1) << control.err;
  EXPECT_NE(control.err.find("a\\x0Ab\\x1B[31mc"), std::string::npos) << control.err;
}

// A huge direction is normalised in double: the same light as its unit vector, not a zero one.
TEST(Cli, HugeLightDirectionsNormaliseToTheSameLight) {
  auto receivers = [](const std::string& direction) {
    const std::string out = test::makeTempFolder("light-dir");
    const test::CommandResult r = test::runShadowfit({"compare", "--size", "96x54", "--techniques", "basic@256",
                                                      "--light-dir", direction, "--out", out});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out + "/metrics.json");
    return nlohmann::json::parse(in)["techniques"][0].at("receivers").get<long>();
  };
  const long unit = receivers("1,-1,0.5");
  EXPECT_GT(unit, 1000);
  EXPECT_EQ(receivers("1e30,-1e30,5e29"), unit);
}

// export never reports a write it did not make: not a regular file, a folder, a missing folder,
// a scene that would give a file our loader refuses.
TEST(Cli, ExportRefusesOutputsItCannotWrite) {
  const std::string folder = test::makeTempFolder("export-bad");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--out", "/dev/full"}, "not a regular file"},
      {{"--out", folder}, "it is a folder"},
      {{"--out", folder + "/missing/x.glb"}, "no folder"},
      {{"--out", folder + "/c.glb", "--what", "characters"}, "no characters"},
  };
  for (const auto& [args, message] : cases) {
    std::vector<std::string> command = {"export", "--scene", "box"};
    command.insert(command.end(), args.begin(), args.end());
    const test::CommandResult r = test::runShadowfit(command);
    EXPECT_EQ(r.exitCode, 1) << message << ": " << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_TRUE(std::filesystem::is_empty(folder));
}

// A disk that fills mid-write: a small tmpfs (needs root to mount; skipped otherwise). The
// failure is reported, and the file that was there is left whole.
TEST(Cli, AFullDiskFailsTheWriteAndKeepsTheOldFile) {
  const std::string folder = test::makeTempFolder("export-full");
  if (std::system(("mount -t tmpfs -o size=64k tmpfs '" + folder + "' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (not root?)";
  const std::string glb = folder + "/scene.glb";
  const test::CommandResult small = test::runShadowfit({"export", "--scene", "box", "--out", glb});
  EXPECT_EQ(small.exitCode, 0) << small.err;
  const std::vector<char> before = test::readFileBytes(glb);
  const test::CommandResult big = test::runShadowfit({"export", "--scene", "default", "--out", glb});
  EXPECT_EQ(big.exitCode, 1) << big.err;
  EXPECT_NE(big.err.find("No space left on device"), std::string::npos) << big.err;
  EXPECT_TRUE(big.out.empty()) << big.out;
  EXPECT_EQ(test::readFileBytes(glb), before);
  int files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++files;
  EXPECT_EQ(files, 1) << "a temporary file was left";
  const test::CommandResult loads = test::runShadowfit({"info", "--scene", glb});
  EXPECT_EQ(loads.exitCode, 0) << loads.err;
  std::system(("umount '" + folder + "'").c_str());
}

// The default scene's own options (--lights, --copies, --cutout) follow one rule: refused on any
// other scene, built-in or file (a suite passes them to its default-scene views only). Options
// that some command combination cannot honour are refused by name, not ignored.
// A study as a file: --settings FILE.json gives any of the command's options by name, the
// command line wins, and a key the command lacks, a file that is no JSON object or is missing
// are refused by name (exit 2).
TEST(Cli, ASettingsFileGivesTheCommandsOptionsAndTheCommandLineWins) {
  const std::string dir = test::makeTempFolder("settings");
  const std::string study = dir + "/study.json", bad = dir + "/bad.json", list = dir + "/list.json";
  std::ofstream(study) << R"({"technique": "fit-shadowed@2x256/pcf3", "size": "64x36", "inset": true, "quiet": false})";
  const std::string old = dir + "/old.json";
  std::ofstream(old) << R"({"partitions": 2})";
  std::ofstream(bad) << R"({"techniqe": "basic"})";
  std::ofstream(list) << R"([1, 2])";
  const test::CommandResult r =
      test::runShadowfit({"render", "--settings", study, "--technique", "fit-shadowed@2x256", "--out", dir + "/out"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("(fit-shadowed@2x256, sun light, 64x36, shadow map 256^2"), std::string::npos) << r.out;
  // An option that moved into the technique entry is refused by its new spelling, from a file too.
  const test::CommandResult moved = test::runShadowfit({"render", "--settings", old, "--out", dir + "/out"});
  EXPECT_EQ(moved.exitCode, 2);
  EXPECT_NE(moved.err.find("--partitions moved into the --technique entry: write the layer count K"), std::string::npos) << moved.err;
  const test::CommandResult unknown = test::runShadowfit({"render", "--settings=" + bad, "--out", dir + "/out"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_NE(unknown.err.find("settings file '" + bad + "': render has no option --techniqe (see 'shadowfit render --help')"),
            std::string::npos)
      << unknown.err;
  const test::CommandResult notObject = test::runShadowfit({"render", "--settings", list});
  EXPECT_EQ(notObject.exitCode, 2);
  EXPECT_NE(notObject.err.find("must be one JSON object of option names and values"), std::string::npos) << notObject.err;
  const test::CommandResult missing = test::runShadowfit({"info", "--settings", dir + "/none.json"});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("cannot be read"), std::string::npos) << missing.err;
}

TEST(Cli, OptionsThatCannotApplyAreRefusedByName) {
  const std::string out = test::makeTempFolder("refused");
  for (const char* own : {"--lights", "--copies", "--cutout"}) {
    std::vector<std::string> args = {"render", "--scene", "box", "--out", out, own};
    if (std::string(own) != "--cutout") args.push_back("3");
    const test::CommandResult r = test::runShadowfit(args);
    EXPECT_EQ(r.exitCode, 1) << own;
    EXPECT_NE(r.err.find(std::string(own) + " applies to the built-in default scene, not to 'box'"), std::string::npos) << r.err;
  }
  const test::CommandResult region = test::runShadowfit({"compare", "--lights", "2", "--cutout-region", "--lamp-techniques", "atlas@1024", "--out", out});
  EXPECT_EQ(region.exitCode, 2);
  EXPECT_NE(region.err.find("--cutout-region"), std::string::npos) << region.err;
  const test::CommandResult sweep = test::runShadowfit({"bench", "--sweep", "lights", "--lights", "4"});
  EXPECT_EQ(sweep.exitCode, 2);
  EXPECT_NE(sweep.err.find("lights sets --lights itself"), std::string::npos) << sweep.err;
  const test::CommandResult resSweep =
      test::runShadowfit({"bench", "--sweep", "shadow-res", "--techniques", "basic@1024", "--lamp-techniques", "atlas@1024"});
  EXPECT_EQ(resSweep.exitCode, 2);
  EXPECT_NE(resSweep.err.find("shadow-res scales the main light's techniques"), std::string::npos) << resSweep.err;
  // Lamp entries get the lamps' messages; an evsm entry uses --evsm-bleed (no note).
  const test::CommandResult filter = test::runShadowfit({"compare", "--lights", "2", "--lamp-techniques", "atlas@1024/pcss", "--out", out});
  EXPECT_EQ(filter.exitCode, 2);
  EXPECT_NE(filter.err.find("the lamps' lookup filters with point, bilinear, pcf, gauss or castano; pcss serves the sun's LightFitter"),
            std::string::npos)
      << filter.err;
  const test::CommandResult stray = test::runShadowfit({"compare", "--lights", "2", "--lamp-techniques", ",atlas@1024", "--out", out});
  EXPECT_NE(stray.err.find("an empty entry"), std::string::npos) << stray.err;
  // Messages: the apostrophe in "the lamps' peers" cuts nothing; an empty "--camera=" takes no
  // option as its value; compare's resolutions are in its entries; "1e3" is no integer; each list
  // takes its own kind and names the other.
  const test::CommandResult mixed = test::runShadowfit({"compare", "--lights", "2", "--lamp-techniques", "per-light@1024,basic@256", "--out", out});
  EXPECT_NE(mixed.err.find("'basic@256' is no lamps' technique (RULE@SIDE[/FILTER][+FLAG...]: per-light, atlas, fit-atlas, none); the main "
                           "light's go in --techniques"),
            std::string::npos)
      << mixed.err;
  const test::CommandResult lampInLight = test::runShadowfit({"compare", "--lights", "2", "--techniques", "atlas@1024", "--out", out});
  EXPECT_NE(lampInLight.err.find("'atlas@1024' is a lamps' technique"), std::string::npos) << lampInLight.err;
  const test::CommandResult camera = test::runShadowfit({"render", "--camera=", "--size", "64x36", "--out", out});
  EXPECT_EQ(camera.exitCode, 2);
  EXPECT_NE(camera.err.find("--camera= gives an empty value"), std::string::npos) << camera.err;
  const test::CommandResult res = test::runShadowfit({"compare", "--shadow-res", "256", "--out", out});
  EXPECT_EQ(res.exitCode, 2);
  EXPECT_NE(res.err.find("--shadow-res moved into each --techniques entry: write the resolution RES"), std::string::npos) << res.err;
  for (const auto& [args, named] : std::vector<std::pair<std::vector<std::string>, std::string>>{
           {{"render", "--filter", "pcf5"}, "--filter moved into the --technique entry"},
           {{"view", "--warp"}, "--warp moved into the --technique entry: write the flag +warp"},
           {{"compare", "--stabilize", "off"}, "--stabilize moved into each --techniques entry: write the flag +snap or +nosnap"},
           {{"bench", "--caster-pass", "culled"}, "--caster-pass moved into each --techniques entry"},
           {{"render", "--lamp-shadows", "atlas@4096"}, "--lamp-shadows is now --lamp-technique"},
           {{"compare", "--technique", "basic@2048"}, "compare takes a list: --techniques"}}) {
    const test::CommandResult r = test::runShadowfit(args);
    EXPECT_EQ(r.exitCode, 2) << named;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
  }
  const test::CommandResult rays = test::runShadowfit({"compare", "--truth-rays", "1e3", "--out", out});
  EXPECT_EQ(rays.exitCode, 2);
  EXPECT_NE(rays.err.find("expected an integer, got '1e3'"), std::string::npos) << rays.err;
  const test::CommandResult bleed =
      test::runShadowfit({"compare", "--size", "64x36", "--evsm-bleed", "0.3", "--techniques", "basic@256/evsm", "--out", out});
  EXPECT_EQ(bleed.exitCode, 0) << bleed.err;
  EXPECT_EQ(bleed.err.find("--evsm-bleed"), std::string::npos) << bleed.err;
}

// --help in groups, in one order (scene and light, techniques, measuring, output, then the
// research and tuning switches last), every option of a command in a named group (only -h left in
// "Options"), and what comes before the research group fits a screen (50 lines).
TEST(Cli, HelpListsItsGroupsInOrderWithTheResearchSwitchesLast) {
  for (const char* command : {"render", "compare", "bench", "view", "export"}) {
    const test::CommandResult r = test::runShadowfit({command, "--help"});
    ASSERT_EQ(r.exitCode, 0) << command;
    std::size_t last = 0;
    for (const char* group : {"Scene and light:", "Techniques:", "Measuring:", "Output:", "Options:", "Research and tuning switches"}) {
      const std::size_t at = r.out.find(std::string("\n") + group);
      if (at == std::string::npos) continue;  // export has no techniques
      EXPECT_GT(at, last) << command << ": " << group << " out of order";
      last = at;
    }
    const std::size_t options = r.out.find("\nOptions:\n");
    ASSERT_NE(options, std::string::npos) << command;
    const std::string ungrouped = r.out.substr(options, r.out.find("\n\n", options + 1) - options);
    EXPECT_EQ(std::count(ungrouped.begin(), ungrouped.end(), '\n'), 2) << command << " has options in no group:" << ungrouped;
    if (std::string(command) == "export") continue;
    const std::size_t research = r.out.find("\nResearch and tuning switches");
    ASSERT_NE(research, std::string::npos) << command;
    EXPECT_LE(std::count(r.out.begin(), r.out.begin() + static_cast<std::ptrdiff_t>(research), '\n'), 50) << command << ":\n" << r.out;
    for (const char* option : {"--control", "--reduce", "--keep-test", "--keep-plane", "--outside", "--light-depth", "--opaque-casters",
                               "--bias-slope", "--split-lambda"})
      EXPECT_GT(r.out.find(std::string("  ") + option + " "), research) << command << ": " << option;
  }
}

// Options a combination ignores are named once on stderr; the run goes on.
TEST(Cli, IgnoredOptionsAreSaidOnce) {
  const std::string out = test::makeTempFolder("ignored");
  const test::CommandResult r = test::runShadowfit({"compare", "--scene", "box", "--opaque-casters", "--light", "spot",
                                                    "--light-dir", "1,-1,0", "--size", "64x36", "--techniques",
                                                    "basic@256,fit-visible@256", "--out", out});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("--opaque-casters draws cut-out casters opaque; 'box' has none"), std::string::npos) << r.err;
  for (const char* option : {"--opaque-casters", "--light-dir"}) {
    const std::size_t first = r.err.find(option);
    EXPECT_NE(first, std::string::npos) << option << ": " << r.err;
    EXPECT_EQ(r.err.find(option, first + 1), std::string::npos) << option << " said twice: " << r.err;
  }
  // --quiet: errors only.
  const test::CommandResult quiet = test::runShadowfit({"compare", "--quiet", "--scene", "box", "--opaque-casters", "--light", "spot",
                                                        "--light-dir", "1,-1,0", "--size", "64x36", "--techniques", "basic@256", "--out", out});
  EXPECT_EQ(quiet.exitCode, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "");
}

// Fitting options that no technique of the run uses, and --tess on a scene without smooth
// characters, are named with what ignores them; options some technique uses are not.
TEST(Cli, OptionsTheTechniquesDoNotUseAreNamed) {
  const std::string out = test::makeTempFolder("unused");
  const test::CommandResult r = test::runShadowfit(
      {"compare", "--scene", "box", "--size", "64x36", "--techniques", "basic@256,csm@2x256", "--tess", "4", "--keep-test",
       "nine", "--partition-layout", "tiles", "--split-lambda", "0.3", "--light-depth", "linear", "--out", out});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  for (const char* line : {"--tess tessellates smooth characters (Catmull-Clark cages); 'box' has none",
                           "--keep-test sets fit-shadowed's keep test; basic@256, csm@2x256 ignore it",
                           "--partition-layout splits fit-visible, fit-shadowed and fit-counted sets",
                           "--light-depth sets the spot light's depth; the sun light ignores it"})
    EXPECT_NE(r.err.find(line), std::string::npos) << line << ": " << r.err;
  EXPECT_EQ(r.err.find("--split-lambda"), std::string::npos) << "csm uses it: " << r.err;
  // Used: nothing said.
  const test::CommandResult used = test::runShadowfit({"render", "--scene", "box", "--size", "64x36", "--technique",
                                                       "fit-shadowed@2048", "--keep-test", "nine", "--out", out});
  EXPECT_EQ(used.exitCode, 0) << used.err;
  EXPECT_EQ(used.err.find("warning"), std::string::npos) << used.err;
}

// A run that cannot fit in memory is refused before it starts, naming what it needs and has.
TEST(Cli, RunsTooLargeForMemoryAreRefusedUpFront) {
  const std::string out = test::makeTempFolder("too-large");
  const test::CommandResult r = test::runShadowfit({"compare", "--size", "16384x16384", "--out", out});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("compare needs about"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("GiB is available"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::is_empty(out));
  // Twenty configurations of 8 x 16384^2 at 16384^2: some 300 GiB, more than any machine here.
  std::string techniques;
  for (const char* technique : {"csm", "fit-visible"})
    for (const char* filter : {"point", "bilinear", "pcf3", "pcf5", "pcf7", "pcf9", "gauss3", "gauss5", "gauss7", "gauss9"})
      techniques.append(techniques.empty() ? "" : ",").append(technique).append("@8x16384/").append(filter);
  const test::CommandResult bench = test::runShadowfit({"bench", "--size", "16384x16384", "--techniques", techniques});
  EXPECT_EQ(bench.exitCode, 1) << bench.err;
  EXPECT_NE(bench.err.find("bench needs about"), std::string::npos) << bench.err;
}

// The MiB a run's log line "NAME N MiB" gives (SHADOWFIT_LOG=info), or -1.
long loggedMiB(const std::string& err, const std::string& name) {
  const std::size_t at = err.find(name);
  return at == std::string::npos ? -1 : std::stol(err.substr(at + name.size()));
}

// The estimate counts the scene (its buffers, a smooth cage's patches, the truth's Embree scene):
// what a 10k-quad cage adds to compare's peak memory over a 14-triangle box is covered by what it
// adds to the estimate, and not overstated twice over.
TEST(Cli, TheMemoryEstimateCoversTheScenesBuffersPatchesAndTruth) {
  const std::string folder = test::makeTempFolder("memory-scene");
  std::ofstream cage(folder + "/grid.obj");
  const int n = 100;
  for (int z = 0; z <= n; ++z)
    for (int x = 0; x <= n; ++x) cage << "v " << x << " 0 " << z << "\n";
  for (int z = 0; z < n; ++z)
    for (int x = 0; x < n; ++x) {
      const int a = z * (n + 1) + x + 1, c = a + n + 1;
      cage << "f " << a << " " << c << " " << c + 1 << " " << a + 1 << "\n";
    }
  cage.close();
  long estimate[2], peak[2];
  const std::string scenes[2] = {"box", folder + "/grid.obj"};
  for (int i = 0; i < 2; ++i) {
    const test::CommandResult r =
        test::runShadowfit({"compare", "--scene", scenes[i], "--size", "128x72", "--techniques", "basic@512,fit-visible@512",
                            "--out", folder + "/out"},
                           {"env", "SHADOWFIT_LOG=info"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    estimate[i] = loggedMiB(r.err, "compare: memory estimate ");
    peak[i] = loggedMiB(r.err, "compare: peak resident memory ");
    ASSERT_GE(estimate[i], 0) << r.err;
    ASSERT_GT(peak[i], 0) << r.err;
  }
  const long grown = peak[1] - peak[0], estimated = estimate[1] - estimate[0];
  EXPECT_GT(grown, 100) << "a 10k-quad cage should cost hundreds of MiB";
  EXPECT_LE(grown, estimated * 5 / 4) << "estimated " << estimated << " MiB more, grew " << grown;
  EXPECT_LE(estimated, 2 * grown) << "estimated " << estimated << " MiB more, grew " << grown;
}

// The estimate counts textures and instances too: a scene JSON naming a model with a 4096^2
// texture 1000 times grows compare's peak over the box by what the estimate (with what the loaded
// scene holds) grows, within a fifth below and twice above; it used to count neither (an estimate
// of 17 MiB beyond the scene for a peak of 392 MiB).
TEST(Cli, TheMemoryEstimateCoversTexturesAndInstances) {
  const std::string folder = test::makeTempFolder("memory-instances");
  Image texture{4096, 4096, {}};
  texture.rgba.resize(std::size_t{4096} * 4096 * 4);
  for (std::size_t i = 0; i < texture.rgba.size(); ++i) texture.rgba[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 255 : (i / 4096) % 251);
  writePng(folder + "/big.png", texture);
  nlohmann::json quad = nlohmann::json::parse(test::texturedQuad().gltfWithDataUri());
  quad["images"] = nlohmann::json::array({{{"uri", "big.png"}}});
  std::ofstream(folder + "/quad.gltf") << quad.dump();
  nlohmann::json many;
  for (int i = 0; i < 1000; ++i) many["models"].push_back({{"file", "quad.gltf"}, {"translation", {(i % 32) * 3.0, 0.0, (i / 32) * 3.0}}});
  std::ofstream(folder + "/many.json") << many.dump();
  long estimate[2], peak[2];
  const std::string scenes[2] = {"box", folder + "/many.json"};
  for (int i = 0; i < 2; ++i) {
    const test::CommandResult r = test::runShadowfit(
        {"compare", "--scene", scenes[i], "--size", "128x72", "--techniques", "basic@512,fit-visible@512", "--out", folder + "/out"},
        {"env", "SHADOWFIT_LOG=info"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    estimate[i] = loggedMiB(r.err, "compare: memory estimate ") + loggedMiB(r.err.substr(r.err.find("compare: memory estimate ")), "beyond the ");
    peak[i] = loggedMiB(r.err, "compare: peak resident memory ");
    ASSERT_GT(peak[i], 0) << r.err;
  }
  const long grown = peak[1] - peak[0], estimated = estimate[1] - estimate[0];
  EXPECT_GT(grown, 150) << "a 4096^2 texture in two renderers should cost hundreds of MiB";
  EXPECT_GE(estimated, grown * 4 / 5) << "estimated " << estimated << " MiB more, grew " << grown;
  EXPECT_LE(estimated, 2 * grown) << "estimated " << estimated << " MiB more, grew " << grown;
}

// Where the driver reports free GPU memory, the textures are held against it: the message names
// the need and what the GPU has; with nothing reported (llvmpipe) nothing is refused.
TEST(Cli, TexturesBeyondTheGpusFreeMemoryAreRefused) {
  const std::uint64_t gib = 1ull << 30;
  const std::string problem = cli::gpuMemoryProblem("compare", 30 * gib, 8 * gib, "2 techniques");
  EXPECT_EQ(problem, "compare needs about 30.0 GiB of GPU memory (2 techniques), but the GPU reports 8.0 GiB free; "
                     "use a smaller --size, fewer techniques or smaller shadow maps");
  EXPECT_TRUE(cli::gpuMemoryProblem("compare", 7 * gib, 8 * gib, "").empty());
  EXPECT_TRUE(cli::gpuMemoryProblem("compare", 30 * gib, 0, "").empty());
  // The estimate counts the shadow-map set: 8 layers of 16384^2 at 4 bytes are 8 GiB alone.
  RenderSettings settings = test::smallFrame(FitTechnique::VisiblePixels, 64, 64, 16384);
  settings.fit.partitions = 8;
  EXPECT_GE(cli::rendererTextureBytes(settings), 8 * gib);
  EXPECT_GT(cli::compareTextureBytesPerTechnique(settings), cli::rendererTextureBytes(settings));
  // The query answers on this context: what the driver reports, or 0 where it reports nothing.
  test::glContext();
  const bool reports = epoxy_has_gl_extension("GL_NVX_gpu_memory_info") || epoxy_has_gl_extension("GL_ATI_meminfo");
  EXPECT_EQ(gl::availableGpuMemoryBytes() > 0, reports);
}

TEST(Cli, UnwritableOutputFolderExitsOne) {
  const std::string folder = test::makeTempFolder("cli-unwritable");
  const std::string file = folder + "/plain-file";
  std::ofstream(file) << "not a folder";
  const test::CommandResult r = test::runShadowfit({"render", "--size", "64x64", "--out", file + "/frames"});
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("output folder"), std::string::npos) << r.err;
  std::filesystem::remove_all(folder);
}

TEST(Cli, InfoNamesRendererAndPlatform) {
  const test::CommandResult r = test::runShadowfit({"info"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* field : {"GL vendor", "GL renderer", "GL version", "EGL platform"})
    EXPECT_NE(r.out.find(field), std::string::npos) << r.out;
}

TEST(Cli, RenderWritesThreeDifferentFramesAndOneSummaryLine) {
  const std::string folder = test::makeTempFolder("cli-render");
  const test::CommandResult r = test::runShadowfit(
      {"render", "--size", "192x108", "--technique", "basic@512", "--frames", "3", "--fps", "4", "--inset", "--out", folder});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(lineCount(r.out), 1) << r.out;
  EXPECT_NE(r.out.find("3 frames"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(folder), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ms/frame"), std::string::npos) << r.out;
  std::vector<std::vector<char>> frames;
  for (const char* name : {"frame_0000.png", "frame_0001.png", "frame_0002.png"}) {
    frames.push_back(test::readFileBytes(folder + "/" + name));
    EXPECT_GT(frames.back().size(), 1000u) << name;
  }
  EXPECT_NE(frames[0], frames[1]);
  EXPECT_NE(frames[1], frames[2]);
  EXPECT_FALSE(std::filesystem::exists(folder + "/frame_0003.png"));
  std::filesystem::remove_all(folder);
}

// --shadow-samples counts the depth writes of the shadow pass: the scene fit leaves much of its map
// empty (the light's box around the scene), the fit to the shadowed pixels fills its crop with
// casters over receivers; render also writes each frame's layers.
TEST(Cli, RenderCountsShadowSamplesPerTexelAndWritesLayers) {
  const std::string folder = test::makeTempFolder("cli-samples");
  double perTexel[2] = {0.0, 0.0};
  for (int k = 0; k < 2; ++k) {
    const test::CommandResult r = test::runShadowfit({"render", "--size", "192x108", "--time", "12",
                                                      "--technique", k == 0 ? "basic@512" : "fit-shadowed@512",
                                                      "--shadow-samples", "--out", folder});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::size_t at = r.out.find("shadow pass: ");
    ASSERT_NE(at, std::string::npos) << r.out;
    perTexel[k] = std::stod(r.out.substr(at + 13));
    const std::vector<char> text = test::readFileBytes(folder + "/layers.json");
    const nlohmann::json layers = nlohmann::json::parse(text.begin(), text.end());
    EXPECT_EQ(layers.at("frames").size(), 1u);
    EXPECT_EQ(layers["frames"][0].at("layers").size(), 1u);
  }
  EXPECT_GT(perTexel[0], 0.1);
  EXPECT_GT(perTexel[1], perTexel[0]);
  std::filesystem::remove_all(folder);
}

// Each way of getting no context names its real cause (Mesa is installed here).
TEST(Cli, NoGlContextIsOneLineNamingTheCauseAndExitOne) {
  struct Case {
    std::vector<std::string> prefix;
    std::string cause;
  };
  std::vector<Case> cases = {{{"env", "SHADOWFIT_EGL_PLATFORM=bogus"}, "is not a platform"}};
#ifndef __SANITIZE_ADDRESS__  // AddressSanitizer's shadow memory cannot start under an address-space limit
  cases.push_back({{"sh", "-c", "ulimit -v 200000; exec \"$0\" \"$@\""}, "ulimit -v"});
#endif
  for (const Case& c : cases) {
    const test::CommandResult r = test::runShadowfit({"info"}, c.prefix);
    EXPECT_EQ(r.exitCode, 1) << r.err;
    EXPECT_EQ(lineCount(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(c.cause), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("install Mesa"), std::string::npos) << r.err;
  }
  // Forcing the GPU device where there is none says so (on a GPU machine this one starts).
  const test::CommandResult device = test::runShadowfit({"info"}, {"env", "SHADOWFIT_EGL_PLATFORM=device"});
  if (device.exitCode != 0) {
    EXPECT_EQ(lineCount(device.err), 1) << device.err;
    EXPECT_NE(device.err.find("SHADOWFIT_EGL_PLATFORM=device"), std::string::npos) << device.err;
  }
}

}  // namespace
}  // namespace shadowfit
