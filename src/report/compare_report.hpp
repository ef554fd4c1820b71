// The results of `shadowfit compare` and their written forms: metrics.json (schema in the
// docs/guide/commands.md), a self-contained report.html (relative links to the PNGs beside it) and the console
// table.
#pragma once

#include "reference/shadow_metrics.hpp"
#include "render/technique_spec.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace shadowfit {

struct TechniqueResult {
  TechniqueSpec spec;
  ShadowMetrics average;
  std::vector<ShadowMetrics> perFrame;
  // Sets of K > 1 fitted layers: per frame, whether the fit chose light-space tiles (else depth
  // partitions); empty otherwise.
  std::vector<bool> tilesPerFrame;
  std::string imageFolder;  // relative to the report, e.g. "basic@2048"

  // The spread over frames that an average hides.
  double worstFrameMismatch() const {
    double worst = 0.0;
    for (const ShadowMetrics& m : perFrame) worst = std::max(worst, m.mismatch);
    return worst;
  }
  int framesAbove(double mismatch) const {
    return static_cast<int>(std::count_if(perFrame.begin(), perFrame.end(),
                                          [mismatch](const ShadowMetrics& m) { return m.mismatch > mismatch; }));
  }
};

// The mismatch above which a frame counts as a bad one in the report (0.1%).
inline constexpr double kBadFrameMismatch = 0.001;

struct CompareResults {
  std::string scene;
  std::string light;
  int width = 0;
  int height = 0;
  std::vector<double> frameTimes;  // of the frames measured
  bool partial = false;            // interrupted: fewer frames than asked for
  std::size_t reportFrame = 0;  // the frame the images show: the one with the most errors
  // The animations' stretch (report/worst_stretch.hpp): its first and last frame.
  std::size_t stretchFirst = 0, stretchLast = 0;
  double truthMsPerFrame = 0.0;
  // An area light (--light-size > 0): its size as given (the sun's angular diameter in degrees, a
  // local light's radius in metres) and the truth's shadow rays per receiver; 0 for a hard light.
  // --cutout-region: R is only the cut-out casters' shadow region (reference/cutout_region.hpp).
  bool cutoutRegion = false;
  double lightSize = 0.0;
  int truthRays = 0;
  bool soft() const { return lightSize > 0.0; }
  std::vector<TechniqueResult> techniques;

  // The fewest receivers a measurement may rest on: kMinReceiverShare of the pixels measured.
  std::int64_t minimumReceivers() const;
  // Whether the techniques' receivers (the same for all: one camera) fall short of it.
  bool tooFewReceivers() const;
};

// Below this share of the measured pixels (width x height x frames), a run's metrics rest on too
// few receivers to mean anything (the camera looks away from the scene, or the scene is a speck):
// compare warns, flags metrics.json and exits kExitTooFewReceivers.
inline constexpr double kMinReceiverShare = 0.001;

// File names inside each technique's image folder.
inline constexpr const char* kFramePng = "frame.png";
inline constexpr const char* kCropPng = "crop.png";
inline constexpr const char* kErrorPng = "error.png";
inline constexpr const char* kTexelsPng = "texels_per_pixel.png";
inline constexpr const char* kLayersPng = "layers.png";  // the layer that served each receiver
inline constexpr const char* kAnimationWebp = "stretch.webp";  // error maps over the worst stretch
// An area light's: each technique's factor against the truth's visibility (red too light, blue too dark).
inline constexpr const char* kVisibilityErrorPng = "visibility_error.png";
// In the output folder, for an area light: the truth's visibility (white lit, black shadowed).
inline constexpr const char* kTruthVisibilityPng = "truth_visibility.png";
// In the output folder: every technique's frame in a row over its magnified crop (thesis Fig. 3-2).
inline constexpr const char* kStripPng = "strip.png";

void writeMetricsJson(const std::string& path, const CompareResults& results);
// The console summary: a row per technique, then one line naming the frames and the report.
void printCompareTable(std::FILE* out, const CompareResults& results, const std::string& reportPath);
void writeHtmlReport(const std::string& path, const CompareResults& results);

}  // namespace shadowfit
