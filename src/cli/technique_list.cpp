#include "cli/technique_list.hpp"

#include "cli/cli_common.hpp"

#include <set>
#include <stdexcept>

namespace shadowfit::cli {

TechniqueSpec parseTechniqueSpec(const std::string& text) {
  if (namesLampRule(text))
    throw std::invalid_argument("'" + text + "' is a lamps' technique: render and view take it in --lamp-technique, compare and "
                                "bench in --lamp-techniques");
  TechniqueSpec spec;
  static_cast<TechniqueEntry&>(spec) = parseTechniqueEntry(text, casterPassNames());
  for (const std::string& flag : spec.callerFlags) {
    if (spec.casterPass)
      throw std::invalid_argument("'" + text + "': +" + toString(*spec.casterPass) + " and +" + flag +
                                  " are both caster passes; name one");
    spec.casterPass = parseCasterPass(flag);
  }
  spec.name = text;
  return spec;
}

std::vector<std::string> listEntries(const std::string& list) {
  std::vector<std::string> entries;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    entries.push_back(list.substr(start, comma - start));
    start = comma + 1;
    if (entries.back().empty()) throw std::invalid_argument("an empty entry in '" + list + "' (a stray comma?)");
  }
  return entries;
}

std::vector<TechniqueSpec> parseTechniqueList(const std::string& text) {
  std::vector<TechniqueSpec> specs;
  std::set<std::string> seen;
  for (const std::string& entry : listEntries(text)) {
    specs.push_back(parseTechniqueSpec(entry));
    // The canonical spelling: basic@1024/point and basic@1024 are one technique.
    if (!seen.insert(specs.back().text()).second)
      throw std::invalid_argument("'" + entry + "' is listed twice (as " + specs.back().text() + ")");
  }
  return specs;
}

void checkLayersServable(const std::vector<TechniqueSpec>& specs, const LightFitSettings& fit, LightType light, const char* option) {
  for (const TechniqueSpec& spec : specs) {
    if (const std::optional<OptionProblem> p = servingProblem(fit, spec.technique, spec.partitions, light))
      throw CLI::ValidationError(p->option == "--technique" ? option : p->option,
                                 "'" + spec.name + "': " + p->message);
    LightFitSettings warped = entrySettings(fit, spec.technique, spec.partitions, light);
    warped.warp = true;
    if (spec.warp && !warpsFit(warped))
      throw CLI::ValidationError(option, "'" + spec.name + "': +warp serves fit-visible and fit-shadowed of the sun with one layer");
    if (const std::string p = casterDrawingProblem(light, spec.casterPass.value_or(CasterDrawing::PerLayer)); !p.empty())
      throw CLI::ValidationError(option, "'" + spec.name + "': +" + p);
  }
}

}  // namespace shadowfit::cli
