// The lamps' shadows against ray-traced truth, per lamp and over all (pixel, lamp) pairs: the
// receivers are the pairs a lamp reaches (lamp_metrics.frag's bits), mismatch splits into false-lit
// and false-shadow, and the sampling measure r = sqrt(|det J|), J = d(slot texel coordinates) /
// d(screen pixels), with its 5th and 50th percentiles and the share with r < 1, over the pairs
// whose lamp had a slot. GL-free.
#pragma once

#include "lamps/lamp_layout.hpp"
#include "reference/lamp_samples.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace shadowfit {

struct LampMetrics {
  std::int64_t receivers = 0;
  std::int64_t falseLit = 0;      // test lit, truth shadowed (a lamp without a slot: every shadowed pair)
  std::int64_t falseShadow = 0;   // test shadowed, truth lit
  std::int64_t truthShadowed = 0;
  std::int64_t served = 0;        // receivers a slot sampled: the face had one and they lay in its view
  std::int64_t undersampled = 0;  // served receivers with r < 1
  std::int64_t grazing = 0;        // receivers the lamp grazes (N.L < kGrazingNdotL of shadow_metrics.hpp)
  std::int64_t grazingErrors = 0;  // of those, mismatched
  double texelsPerPixelP05 = 0.0, texelsPerPixelP50 = 0.0;  // over the served receivers

  double mismatch() const { return share(falseLit + falseShadow); }
  double falseLitShare() const { return share(falseLit); }
  double falseShadowShare() const { return share(falseShadow); }
  double servedShare() const { return share(served); }
  double undersampledShare() const { return served > 0 ? static_cast<double>(undersampled) / static_cast<double>(served) : 0.0; }
  double grazingShare() const { return share(grazing); }
  double grazingMismatch() const { return grazing > 0 ? static_cast<double>(grazingErrors) / static_cast<double>(grazing) : 0.0; }
  double steepMismatch() const {
    return receivers > grazing ? static_cast<double>(falseLit + falseShadow - grazingErrors) / static_cast<double>(receivers - grazing) : 0.0;
  }

 private:
  double share(std::int64_t n) const { return receivers > 0 ? static_cast<double>(n) / static_cast<double>(receivers) : 0.0; }
};

struct LampFrameMetrics {
  std::vector<LampMetrics> perLamp;
  LampMetrics total;  // over every (pixel, lamp) pair
};

// One frame: `truthLit` from RayScene::traceLampShadows on the same samples; `layout` and `views`
// (one per slot) the frame's, as LampShadows holds them.
LampFrameMetrics measureLamps(const LampSamples& samples, std::span<const std::uint64_t> truthLit, std::span<const Light> lamps,
                              const LampLayout& layout, std::span<const LampView> views);

// Over frames: counts summed, percentiles the served-weighted mean of the frames'.
LampFrameMetrics averageLampFrames(std::span<const LampFrameMetrics> frames);

}  // namespace shadowfit
