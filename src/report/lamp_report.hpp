// The results of `shadowfit compare --techniques per-light@RES,atlas@SIDE` (the scene's lamps
// against ray-traced truth) and their written forms: metrics.json, report.html with a per-lamp
// table and each technique's worst lamp's error map, and the console tables.
#pragma once

#include "reference/lamp_metrics.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace shadowfit {

struct LampTechniqueResult {
  std::string name;  // as given, e.g. "atlas@8192"
  LampShadowSettings settings;
  long long texels = 0;  // what its map holds
  LampFrameMetrics average;
  std::vector<LampFrameMetrics> perFrame;
  double unshadowedInViewMean = 0.0;  // lamps in view without a slot, per frame
  double inViewMean = 0.0;
  int worstLamp = -1;        // the lamp with the most mismatched pairs over the run
  std::string imageFolder;   // relative to the report

  double worstFrameMismatch() const;
};

struct LampCompareResults {
  std::string scene;
  int width = 0, height = 0;
  std::vector<double> frameTimes;
  bool partial = false;
  std::size_t reportFrame = 0;  // the frame the images show: the one with the most errors
  double truthMsPerFrame = 0.0;
  std::vector<Light> lamps;
  std::vector<LampTechniqueResult> techniques;
};

void printLampCompareTable(std::FILE* out, const LampCompareResults& results, const std::string& reportPath);
void writeLampMetricsJson(const std::string& path, const LampCompareResults& results);
void writeLampHtmlReport(const std::string& path, const LampCompareResults& results);

}  // namespace shadowfit
