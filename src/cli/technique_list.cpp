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

}  // namespace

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
      throw std::invalid_argument("expected TECHNIQUE@[Kx]RES[/FILTER][+OPTION...], got '" + entry + "'");
    TechniqueSpec spec;
    spec.name = entry;
    const std::string technique = entry.substr(0, at);
    // "+OPTION"s at the end: this entry's caster pass or stabilisation (what bench and compare
    // set side by side within one run).
    std::string body = entry;
    if (const std::size_t plus = entry.find('+', at); plus != std::string::npos) {
      body = entry.substr(0, plus);
      std::size_t from = plus + 1;
      while (from <= entry.size()) {
        const std::size_t next = std::min(entry.find('+', from), entry.size());
        const std::string option = entry.substr(from, next - from);
        from = next + 1;
        if (const std::optional<CasterDrawing> pass = parseCasterPass(option); pass && !spec.casterPass)
          spec.casterPass = pass;
        else if (const std::optional<Stabilize> stabilize = fromString<Stabilize>(option); stabilize && !spec.stabilize)
          spec.stabilize = stabilize;
        else if (option == "warp" && !spec.warp)
          spec.warp = true;
        else
          throw std::invalid_argument("unknown or repeated option '" + option + "' in '" + entry + "' (known: caster passes " +
                                      joined(casterPassNames()) + ", stabilize " + joined(namesOf<Stabilize>()) + ", warp)");
      }
    }
    const std::size_t slash = body.find('/', at);
    std::string resolution = body.substr(at + 1, slash == std::string::npos ? std::string::npos : slash - at - 1);
    if (const std::size_t x = resolution.find('x'); x != std::string::npos) {
      const std::string count = resolution.substr(0, x);
      resolution = resolution.substr(x + 1);
      const bool digits = !count.empty() && count.size() <= 2 &&
                          std::all_of(count.begin(), count.end(), [](char c) { return c >= '0' && c <= '9'; });
      spec.partitions = digits ? std::stoi(count) : 0;
      if (spec.partitions < 1 || spec.partitions > kMaxPartitions)
        throw std::invalid_argument("layer count in '" + entry + "' must be 1.." + std::to_string(kMaxPartitions) + ", got '" +
                                    count + "'");
    }
    const std::string filter = slash != std::string::npos ? body.substr(slash + 1) : "point";
    if (const std::optional<FitTechnique> t = fromString<FitTechnique>(technique))
      spec.technique = *t;
    else
      throw std::invalid_argument("unknown technique '" + technique + "' in '" + entry + "' (known: " +
                                  joined(namesOf<FitTechnique>()) + ")");
    if (const std::string problem = checkShadowResolution(resolution); !problem.empty())
      throw std::invalid_argument("shadow resolution in '" + entry + "' " + problem);
    spec.shadowResolution = std::stoi(resolution);
    if (const std::optional<ShadowFilter> f = ShadowFilter::parse(filter))
      spec.filter = *f;
    else
      throw std::invalid_argument("unknown filter '" + filter + "' in '" + entry + "' (known: " +
                                  joined(ShadowFilter::names()) + ")");
    // The canonical spelling: basic@1024/point and basic@1024 are one technique.
    if (!seen.insert(spec.text()).second)
      throw std::invalid_argument("'" + entry + "' is listed twice (as " + spec.text() + ")");
    specs.push_back(spec);
  }
  return specs;
}

void checkLayersServable(const std::vector<TechniqueSpec>& specs, const LightFitSettings& fit, LightType light,
                         CasterDrawing casterPass) {
  for (const TechniqueSpec& spec : specs) {
    if (const std::optional<OptionProblem> p = servingProblem(fit, spec.technique, spec.partitions, light))
      throw CLI::ValidationError("--techniques", "'" + spec.name + "': " + p->message);
    LightFitSettings warped = entrySettings(fit, spec.technique, spec.partitions, light);
    warped.warp = true;
    if (spec.warp && !warpsFit(warped))
      throw CLI::ValidationError("--techniques", "'" + spec.name + "': +warp serves fit-visible and fit-shadowed of the sun with one layer");
    if (const std::string p = casterDrawingProblem(light, spec.casterPass.value_or(casterPass)); !p.empty())
      throw spec.casterPass ? CLI::ValidationError("--techniques", "'" + spec.name + "': +" + p)
                            : CLI::ValidationError("--caster-pass", p);
  }
}

}  // namespace shadowfit::cli
