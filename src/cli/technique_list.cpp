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
  static const std::vector<std::string> names = {"basic", "fit-visible", "fit-shadowed"};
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
      throw std::invalid_argument("expected TECHNIQUE@RES[/FILTER], got '" + entry + "'");
    TechniqueSpec spec;
    spec.name = entry;
    spec.technique = entry.substr(0, at);
    const std::size_t slash = entry.find('/', at);
    const std::string resolution = entry.substr(at + 1, slash == std::string::npos ? std::string::npos : slash - at - 1);
    if (slash != std::string::npos) spec.filter = entry.substr(slash + 1);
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

}  // namespace shadowfit::cli
