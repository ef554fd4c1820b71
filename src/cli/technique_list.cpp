#include "cli/technique_list.hpp"

#include "cli/cli_common.hpp"

#include <shadowfit/shadow_filter.hpp>

#include <algorithm>
#include <set>
#include <stdexcept>

namespace shadowfit::cli {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : "|") + n;
  return out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

const std::vector<std::string>& knownTechniques() {
  static const std::vector<std::string> names = {"basic", "fit-visible", "fit-shadowed", "csm"};
  return names;
}

const std::vector<std::string>& knownFilters() {
  static const std::vector<std::string> names = ShadowFilter::names();
  return names;
}

std::vector<TechniqueSpec> parseTechniqueList(const std::string& text) {
  std::vector<TechniqueSpec> specs;
  std::set<std::string> seen;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string entry = text.substr(start, comma - start);
    start = comma + 1;
    const std::size_t at = entry.find('@');
    if (entry.empty() || at == std::string::npos)
      throw std::invalid_argument("expected TECHNIQUE@[Kx]RES[/FILTER][+PASS], got '" + entry + "'");
    TechniqueSpec spec;
    spec.name = entry;
    spec.technique = entry.substr(0, at);
    // "+PASS" at the end: this entry's caster pass (what bench compares within one run).
    std::string body = entry;
    if (const std::size_t plus = entry.find('+', at); plus != std::string::npos) {
      spec.casterPass = entry.substr(plus + 1);
      body = entry.substr(0, plus);
      if (!contains(knownCasterPasses(), spec.casterPass))
        throw std::invalid_argument("unknown caster pass '" + spec.casterPass + "' in '" + entry + "' (known: " +
                                    joined(knownCasterPasses()) + ")");
    }
    const std::size_t slash = body.find('/', at);
    std::string resolution = body.substr(at + 1, slash == std::string::npos ? std::string::npos : slash - at - 1);
    if (const std::size_t x = resolution.find('x'); x != std::string::npos) {
      const std::string count = resolution.substr(0, x);
      resolution = resolution.substr(x + 1);
      const bool digits = !count.empty() && count.size() <= 2 &&
                          std::all_of(count.begin(), count.end(), [](char c) { return c >= '0' && c <= '9'; });
      spec.partitions = digits ? std::stoi(count) : 0;
      if (spec.partitions < 1 || spec.partitions > kMaxLayers)
        throw std::invalid_argument("layer count in '" + entry + "' must be 1.." + std::to_string(kMaxLayers) + ", got '" +
                                    count + "'");
    }
    if (slash != std::string::npos) spec.filter = body.substr(slash + 1);
    if (!contains(knownTechniques(), spec.technique))
      throw std::invalid_argument("unknown technique '" + spec.technique + "' in '" + entry + "' (known: " +
                                  joined(knownTechniques()) + ")");
    if (const std::string problem = checkShadowResolution(resolution); !problem.empty())
      throw std::invalid_argument("shadow resolution in '" + entry + "' " + problem);
    spec.shadowResolution = std::stoi(resolution);
    if (!contains(knownFilters(), spec.filter))
      throw std::invalid_argument("unknown filter '" + spec.filter + "' in '" + entry + "' (known: " +
                                  joined(knownFilters()) + ")");
    if (!seen.insert(entry).second) throw std::invalid_argument("'" + entry + "' is listed twice");
    specs.push_back(spec);
  }
  return specs;
}

void checkLayersServable(const std::vector<TechniqueSpec>& specs, Reduction reduction) {
  for (const TechniqueSpec& spec : specs)
    if (const std::string problem = partitionProblem(*parseTechnique(spec.technique), spec.partitions, reduction);
        !problem.empty())
      throw CLI::ValidationError("--techniques", "'" + spec.name + "': " + problem);
}

}  // namespace shadowfit::cli
