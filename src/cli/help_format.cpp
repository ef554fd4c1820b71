#include "cli/help_format.hpp"

#include <algorithm>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace shadowfit::cli {
namespace {

constexpr const char* kScene = "Scene and light";
constexpr const char* kTechniques = "Techniques";
constexpr const char* kMeasuring = "Measuring";
constexpr const char* kOutput = "Output";
constexpr const char* kResearch = "Research and tuning switches (the thesis tables' variants, the fit's and the bias's knobs)";
const std::vector<std::string> kOrder = {kScene, kTechniques, kMeasuring, kOutput, "Options", kResearch};

// Each option's group, in the order the groups list them.
const std::vector<std::pair<std::string, const char*>>& groupByName() {
  static const std::vector<std::pair<std::string, const char*>> groups = {
      {"--settings", kScene}, {"--scene", kScene}, {"--animation", kScene}, {"--ground", kScene}, {"--allow-outside-paths", kScene},
      {"--light", kScene}, {"--size", kScene}, {"--frames", kScene}, {"--fps", kScene}, {"--time", kScene},
      {"--camera", kScene}, {"--light-dir", kScene}, {"--light-pos", kScene}, {"--light-size", kScene},
      {"--copies", kScene}, {"--cutout", kScene}, {"--lights", kScene}, {"--what", kScene}, {"--seconds", kScene},
      {"--techniques", kTechniques}, {"--technique", kTechniques}, {"--lamp-techniques", kTechniques},
      {"--lamp-technique", kTechniques}, {"--table", kTechniques}, {"--shadow-res", kTechniques},
      {"--suite", kMeasuring}, {"--truth-rays", kMeasuring}, {"--cutout-region", kMeasuring}, {"--sweep", kMeasuring},
      {"--warmup", kMeasuring}, {"--gpu-times", kMeasuring},
      {"--script", kMeasuring},
      {"--out", kOutput}, {"--json", kOutput}, {"--inset", kOutput}, {"--screenshot", kOutput}, {"--quiet", kOutput},
      {"--split-lambda", kResearch}, {"--partition-blend", kResearch}, {"--partition-layout", kResearch},
      {"--evsm-bleed", kResearch}, {"--bias-constant", kResearch}, {"--bias-slope", kResearch}, {"--normal-offset", kResearch}, {"--receiver-plane", kResearch},
      {"--tess", kResearch}, {"--depth-range", kResearch}, {"--shadow-samples", kResearch}, {"--patch-triangles", kResearch},
      {"--control", kResearch}, {"--reduce", kResearch}, {"--keep-test", kResearch}, {"--keep-plane", kResearch},
      {"--outside", kResearch}, {"--light-depth", kResearch}, {"--opaque-casters", kResearch},
  };
  return groups;
}

// An option's place in groupByName() (past the end if it has none).
std::size_t rank(const CLI::Option* option) {
  const std::vector<std::pair<std::string, const char*>>& groups = groupByName();
  for (std::size_t i = 0; i < groups.size(); ++i)
    if (!option->get_lnames().empty() && groups[i].first == "--" + option->get_lnames().front()) return i;
  return groups.size();
}

class GroupedFormatter : public CLI::Formatter {
 public:
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
    std::ostringstream out;
    out << make_description(app) << make_usage(app, name) << make_positionals(app);
    std::vector<std::string> groups = kOrder;
    for (const std::string& g : app->get_groups())
      if (std::find(groups.begin(), groups.end(), g) == groups.end()) groups.insert(groups.end() - 1, g);
    for (const std::string& group : groups) {
      std::vector<const CLI::Option*> options = app->get_options(
          [&group](const CLI::Option* o) { return o->get_group() == group && o->nonpositional(); });
      std::stable_sort(options.begin(), options.end(), [](const CLI::Option* a, const CLI::Option* b) { return rank(a) < rank(b); });
      if (!group.empty() && !options.empty()) out << make_group(group, false, options);
    }
    out << make_subcommands(app, mode) << '\n' << make_footer(app);
    return out.str();
  }
};

}  // namespace

std::shared_ptr<CLI::Formatter> groupedHelpFormatter() { return std::make_shared<GroupedFormatter>(); }

void groupOptions(CLI::App& command) {
  const std::vector<std::pair<std::string, const char*>>& groups = groupByName();
  for (CLI::Option* option : command.get_options())
    if (const std::size_t r = rank(option); r < groups.size()) option->group(groups[r].second);
}

}  // namespace shadowfit::cli
