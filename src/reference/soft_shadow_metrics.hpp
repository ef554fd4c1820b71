// Quality of a soft shadow against an area light's truth (RayScene::traceVisibility: the
// fraction of the light's disc each receiver sees), over the receivers R of the hard metrics:
// the shadow factor's mean absolute and root-mean-square error, the same inside the truth's
// penumbra, and how wide the penumbrae are against the truth's.
#pragma once

#include "reference/ray_scene.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shadowfit {

// A penumbra texel for the width measure: visibility inside [kPenumbraLow, kPenumbraHigh].
inline constexpr float kPenumbraLow = 0.05f;
inline constexpr float kPenumbraHigh = 0.95f;

// The fewest receivers a penumbra or umbra figure rests on (below it, one receiver moves a ratio
// by more than 1%): fewer, and reports give null / "-" for it.
inline constexpr std::int64_t kMinSoftReceivers = 100;

struct SoftShadowMetrics {
  std::int64_t receivers = 0;  // 0: not measured (a hard light, or no receivers)
  double visibilityMae = 0.0;   // mean |factor - visibility| over R
  double visibilityRmse = 0.0;  // sqrt(mean (factor - visibility)^2) over R
  double penumbraMae = 0.0;     // mean |factor - visibility| where the truth is strictly between 0 and 1
  std::int64_t penumbraReceivers = 0;
  // Light leaking: the mean factor where the truth sees none of the light (its umbra), and how
  // many receivers that is (evsm's leak where casters overlap, and any filter's blur into the umbra).
  double umbraLeak = 0.0;
  std::int64_t umbraReceivers = 0;
  // The receivers whose factor is in the penumbra band [kPenumbraLow, kPenumbraHigh], and whose
  // truth is: along an edge the band's area is its width times the edge's length, so their ratio
  // is the mean penumbra width's (1 right, above 1 too wide).
  std::int64_t estimatePenumbra = 0;
  std::int64_t truthPenumbra = 0;
  double penumbraWidthRatio() const {
    return truthPenumbra > 0 ? static_cast<double>(estimatePenumbra) / static_cast<double>(truthPenumbra) : 0.0;
  }
  // Whether the penumbra figures (MAE, width ratio) and the umbra's leak rest on enough receivers
  // to mean anything: an empty penumbra is no perfect score, a nearly empty one no ratio of 342.
  bool penumbraMeasured() const {
    return penumbraReceivers >= kMinSoftReceivers && truthPenumbra >= kMinSoftReceivers;
  }
  bool umbraMeasured() const { return umbraReceivers >= kMinSoftReceivers; }
};

// One frame: R from the hard `truth` (the receivers), `visibility` the area light's truth per pixel.
SoftShadowMetrics measureSoftShadows(const PixelSamples& samples, const std::vector<Truth>& truth,
                                     const std::vector<float>& visibility);

// Over frames: errors pooled by receivers (RMSE by its squares), counts summed.
SoftShadowMetrics averageSoftOverFrames(std::span<const SoftShadowMetrics> frames);

}  // namespace shadowfit
