#include "report/suite_report.hpp"

#include "util/atomic_file.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <functional>
#include <vector>

namespace shadowfit {
namespace {

std::vector<std::string> techniqueNames(std::span<const SuiteViewResult> views) {
  std::vector<std::string> names;
  for (const SuiteViewResult& v : views)
    for (const TechniqueResult& t : v.results.techniques)
      if (std::find(names.begin(), names.end(), t.spec.name) == names.end()) names.push_back(t.spec.name);
  return names;
}

const TechniqueResult* find(const SuiteViewResult& view, const std::string& name) {
  for (const TechniqueResult& t : view.results.techniques)
    if (t.spec.name == name) return &t;
  return nullptr;
}

void printBlock(std::FILE* out, std::span<const SuiteViewResult> views, const std::vector<std::string>& names, int width,
                const std::function<std::string(const TechniqueResult&)>& cell) {
  std::fprintf(out, "%-*s", width, "technique");
  for (const SuiteViewResult& v : views) std::fprintf(out, " %16s", v.name.c_str());
  std::fprintf(out, "\n");
  for (const std::string& name : names) {
    std::fprintf(out, "%-*s", width, name.c_str());
    for (const SuiteViewResult& v : views) {
      const TechniqueResult* t = find(v, name);
      std::fprintf(out, " %16s", t ? cell(*t).c_str() : "-");
    }
    std::fprintf(out, "\n");
  }
}

std::string formatted(const char* format, double a, double b = 0.0) {
  char text[48];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

}  // namespace

void printSuiteSummary(std::FILE* out, std::span<const SuiteViewResult> views) {
  const std::vector<std::string> names = techniqueNames(views);
  int width = 18;
  for (const std::string& n : names) width = std::max(width, static_cast<int>(n.size()));
  std::fprintf(out, "suite summary over %zu views; mismatch %% (worst frame %%):\n", views.size());
  printBlock(out, views, names, width, [](const TechniqueResult& t) {
    return formatted("%.4f (%.3f)", 100.0 * t.average.mismatch, 100.0 * t.worstFrameMismatch());
  });
  std::fprintf(out, "undersampled %% (served receivers with under one texel per pixel):\n");
  printBlock(out, views, names, width, [](const TechniqueResult& t) { return formatted("%.1f", 100.0 * t.average.undersampled); });
  for (const SuiteViewResult& v : views)
    std::fprintf(out, "  %-8s %s: %s, %s light, %zu frames\n", v.name.c_str(), v.about.c_str(), v.results.scene.c_str(),
                 v.results.light.c_str(), v.results.frameTimes.size());
}

void writeSuiteJson(const std::string& path, std::span<const SuiteViewResult> views, bool interrupted) {
  nlohmann::ordered_json root;
  if (interrupted) root["partial"] = true;  // the views measured so far
  root["views"] = nlohmann::ordered_json::array();
  for (const SuiteViewResult& v : views) {
    nlohmann::ordered_json view;
    view["name"] = v.name;
    view["about"] = v.about;
    view["scene"] = v.results.scene;
    view["light"] = v.results.light;
    view["frames"] = v.results.frameTimes.size();
    if (v.results.partial) view["partial"] = true;
    view["techniques"] = nlohmann::ordered_json::array();
    for (const TechniqueResult& t : v.results.techniques) {
      nlohmann::ordered_json j;
      j["name"] = t.spec.name;
      j["mismatch"] = t.average.mismatch;
      j["worst_frame"] = t.worstFrameMismatch();
      j["false_lit"] = t.average.falseLit;
      j["false_shadow"] = t.average.falseShadow;
      j["undersampled"] = t.average.undersampled;
      j["flips"] = t.average.temporalFlips;
      view["techniques"].push_back(std::move(j));
    }
    root["views"].push_back(std::move(view));
  }
  writeFileAtomically(path, root.dump(2) + "\n");
}

}  // namespace shadowfit
