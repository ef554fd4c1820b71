// compare --suite's summary (cli/compare_suite.hpp): every technique's mean mismatch, worst frame
// and undersampled share on every view, side by side, on the console and in suite.json.
#pragma once

#include "report/compare_report.hpp"

#include <cstdio>
#include <span>
#include <string>

namespace shadowfit {

struct SuiteViewResult {
  std::string name, about;  // the view's folder name and its one line
  CompareResults results;
};

// A row per technique (in the order they first appear), a column per view: mismatch (worst frame)
// in percent, then the undersampled shares; a technique a view could not serve shows "-".
void printSuiteSummary(std::FILE* out, std::span<const SuiteViewResult> views);
// {["partial": true,] "views": [{"name", "about", "scene", "light", "frames", ["partial": true,] "techniques": [{"name", "mismatch",
// "worst_frame", "false_lit", "false_shadow", "undersampled", "flips"}]}]}, rates as fractions.
// `interrupted`: the suite stopped early, its views those measured so far ("partial": true).
void writeSuiteJson(const std::string& path, std::span<const SuiteViewResult> views, bool interrupted);

}  // namespace shadowfit
