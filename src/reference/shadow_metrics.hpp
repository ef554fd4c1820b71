// Quality of a shadow test against ray-traced truth, over the receivers R (geometry pixels with
// N.L > 0 inside the light): mismatch split into false-lit and false-shadow, and the sampling
// measure texels per pixel r = sqrt(|det J|) (Lloyd et al.): its 5th and 50th percentiles and the
// share with r < 1 (magnified, undersampled shadow), taken over the receivers the fitted map
// serves (all of R unless fit-shadowed leaves some to S' or to "lit").
#pragma once

#include "reference/ray_scene.hpp"
#include "reference/soft_shadow_metrics.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shadowfit {

struct ShadowMetrics {
  std::int64_t receivers = 0;
  double mismatch = 0.0;     // share of R where the shadow test (factor >= 1/2 is lit) disagrees with truth
  double falseLit = 0.0;     // test lit, truth shadowed (leaks, peter-panning, missed casters)
  double falseShadow = 0.0;  // test shadowed, truth lit (acne)
  double texelsPerPixelP05 = 0.0;
  double texelsPerPixelP50 = 0.0;
  double undersampled = 0.0;  // share of the served receivers with r < 1
  double served = 0.0;        // share of R whose lookup the fitted map answered
  double factorMae = 0.0;     // mean |shadow factor - truth| over R (truth 1 lit, 0 shadowed)
  double edgeMae = 0.0;       // the same over the receivers within 2 pixels of a truth shadow boundary
  std::int64_t edgeReceivers = 0;
  // The receivers the light grazes (N.L < kGrazingNdotL), where the bias rule limits the test,
  // and the mismatch among them; steepMismatch() is the rest's.
  std::int64_t grazingReceivers = 0;
  double grazingMismatch = 0.0;
  // Shimmering (see measureTemporalFlips): the share of the comparable receivers whose shadow
  // test (factor >= 1/2) changed since the previous frame. 0 for a first frame.
  double temporalFlips = 0.0;
  std::int64_t temporalComparable = 0;  // receivers compared with the previous frame
  double temporalComparableShare = 0.0;  // temporalComparable over the receivers
  // Against an area light's truth (compare with --light-size > 0); soft.receivers is 0 otherwise.
  SoftShadowMetrics soft;
};

// The N.L below which a receiver counts as grazed by the light (ShadowMetrics::grazingReceivers).
inline constexpr float kGrazingNdotL = 0.2f;
// The mismatch among the receivers the light does not graze.
double steepMismatch(const ShadowMetrics& m);

// One frame. Every rate is a fraction in [0, 1]; with no receivers all are 0.
ShadowMetrics measureShadows(const PixelSamples& samples, const std::vector<Truth>& truth);

// Temporal flips on a moving camera. A receiver of the current frame is comparable when the
// previous frame saw its surface point: the point's previous position (PixelSamples::
// previousPosition, which follows skinning) projects into the previous camera onto a pixel whose
// view depth agrees within kTemporalDepthTolerance (not hidden there, not off screen), whose truth
// equals the current one (the truth did not change) and where the point was a receiver. It flips
// when the previous frame's shadow test at that very point (previousShadow, the previous light
// buffer and maps looked up at it) disagrees with the current test. Evaluating both tests at the
// same point, not at the nearest previous pixel, means a still shadow map flips nothing however
// the camera moves.
inline constexpr float kTemporalDepthTolerance = 0.02f;  // relative view depth
enum class TemporalState : std::uint8_t { NotComparable = 0, Steady = 1, Flipped = 2 };
std::vector<TemporalState> classifyTemporal(const PixelSamples& previous, const std::vector<Truth>& previousTruth,
                                            const PixelSamples& current, const std::vector<Truth>& currentTruth);
// Sets metrics' temporal figures from classifyTemporal's states (all 0 without a previous frame).
void setTemporalFlips(ShadowMetrics& metrics, const std::vector<TemporalState>& states);
// The two above in one call.
void measureTemporalFlips(ShadowMetrics& metrics, const PixelSamples& previous, const std::vector<Truth>& previousTruth,
                          const PixelSamples& current, const std::vector<Truth>& currentTruth);

// Over frames: receivers summed, rates pooled (weighted by each frame's receivers), percentiles
// the receiver-weighted mean of the per-frame percentiles.
ShadowMetrics averageOverFrames(std::span<const ShadowMetrics> frames);

// Receivers within `radius` pixels (Chebyshev) of a receiver whose truth differs from a 4-neighbour's.
std::vector<std::uint8_t> nearTruthBoundary(const PixelSamples& samples, const std::vector<Truth>& truth, int radius);

// Per pixel: 0 correct or not a receiver, 1 false-lit, 2 false-shadow.
enum class ShadowError : std::uint8_t { None = 0, FalseLit = 1, FalseShadow = 2 };
std::vector<ShadowError> classifyErrors(const PixelSamples& samples, const std::vector<Truth>& truth);

}  // namespace shadowfit
