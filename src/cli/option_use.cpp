#include "cli/option_use.hpp"

#include "util/log.hpp"

#include <algorithm>
#include <functional>
#include <set>

namespace shadowfit::cli {
namespace {

// The techniques of the list, as the command line wrote them, joined for a message.
std::string listed(const std::vector<TechniqueSpec>& techniques) {
  std::string out;
  for (const TechniqueSpec& t : techniques) out += (out.empty() ? "" : ", ") + t.name;
  return out;
}

}  // namespace

std::vector<std::string> ignoredOptionNotes(const SceneOptions& o, const Scene& scene,
                                            const std::vector<TechniqueSpec>& techniques) {
  // Whether any technique of the list, with the settings it runs with (its entry's filter and
  // flags), uses a setting.
  auto anyUses = [&](const std::function<bool(const LightFitSettings&)>& uses) {
    return std::any_of(techniques.begin(), techniques.end(), [&](const TechniqueSpec& t) { return uses(o.renderSettings(t).fit); });
  };
  const std::string light = toString(o.lightType());
  if (techniques.empty()) return {};
  const std::string them = techniques.size() == 1 ? techniques.front().name + " ignores it" : listed(techniques) + " ignore it";
  std::vector<std::string> notes;
  auto note = [&](const char* option, bool used, const std::string& what, const std::string& ignorer) {
    if (o.given.count(option) && !used) notes.push_back(std::string(option) + " " + what + "; " + ignorer);
  };
  const bool smooth = std::any_of(scene.characters.begin(), scene.characters.end(), [](const Character& c) { return c.smooth(); });
  note("--lamp-technique", !shadedLamps(scene.lights).empty(), "shadows the scene's lamps",
       "'" + o.scene + "' has none (--lights N on the default scene), so it is ignored");
  note("--tess", smooth, "tessellates smooth characters (Catmull-Clark cages)", "'" + o.scene + "' has none, so it is ignored");
  note("--light-depth", o.lightType() == LightType::Spot, "sets the spot light's depth", "the " + light + " light ignores it");
  note("--partition-layout", anyUses([](const LightFitSettings& s) { return analysesView(s) && s.partitions > 1; }),
       "splits fit-visible, fit-shadowed and fit-counted sets of K > 1 layers (a point light's per face)", them);
  note("--keep-test", anyUses(needsCoarsePass), "sets fit-shadowed's keep test", them);
  note("--keep-plane", anyUses(needsCoarsePass), "sets fit-shadowed's keep test", them);
  note("--outside", anyUses(needsCoarsePass), "sets fit-shadowed's lookups outside its map", them);
  note("--split-lambda", anyUses([](const LightFitSettings& s) { return s.technique == FitTechnique::Cascades; }),
       "sets csm's cascade splits", them);
  note("--control", anyUses(analysesView), "sets the fitted techniques' reduction input", them);
  note("--reduce", anyUses(analysesView), "sets the fitted techniques' reduction", them);
  note("--evsm-bleed", anyUses([](const LightFitSettings& s) { return s.filter.kind == ShadowFilter::Kind::Evsm; }),
       "sets the evsm filter's bleed reduction", them);
  note("--partition-blend", anyUses([](const LightFitSettings& s) { return s.partitions > 1; }),
       "blends between the layers of a set of K > 1", them);
  return notes;
}

void warnOnce(const std::string& line) {
  static std::set<std::string> said;
  if (said.insert(line).second) log::warn(line);
}

void warnIgnoredOptions(const SceneOptions& options, const Scene& scene, const std::vector<TechniqueSpec>& techniques) {
  for (const std::string& line : ignoredOptionNotes(options, scene, techniques)) warnOnce(line);
}

}  // namespace shadowfit::cli
