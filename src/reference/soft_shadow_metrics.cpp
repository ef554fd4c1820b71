#include "reference/soft_shadow_metrics.hpp"

#include <cmath>

namespace shadowfit {
namespace {

bool inPenumbraBand(float v) { return v >= kPenumbraLow && v <= kPenumbraHigh; }

}  // namespace

SoftShadowMetrics measureSoftShadows(const PixelSamples& samples, const std::vector<Truth>& truth,
                                     const std::vector<float>& visibility) {
  SoftShadowMetrics m;
  double absolute = 0.0, squared = 0.0, penumbra = 0.0, leak = 0.0;
  for (std::size_t i = 0; i < truth.size() && i < visibility.size(); ++i) {
    if (truth[i] == Truth::NotReceiver || !samples.isReceiver(i)) continue;
    ++m.receivers;
    const double error = static_cast<double>(samples.shadow[i].x) - static_cast<double>(visibility[i]);
    absolute += std::abs(error);
    squared += error * error;
    if (visibility[i] == 0.0f) {
      ++m.umbraReceivers;
      leak += samples.shadow[i].x;
    }
    if (visibility[i] > 0.0f && visibility[i] < 1.0f) {
      ++m.penumbraReceivers;
      penumbra += std::abs(error);
    }
    m.estimatePenumbra += inPenumbraBand(samples.shadow[i].x) ? 1 : 0;
    m.truthPenumbra += inPenumbraBand(visibility[i]) ? 1 : 0;
  }
  if (m.receivers == 0) return m;
  const auto n = static_cast<double>(m.receivers);
  m.visibilityMae = absolute / n;
  m.visibilityRmse = std::sqrt(squared / n);
  m.penumbraMae = m.penumbraReceivers > 0 ? penumbra / static_cast<double>(m.penumbraReceivers) : 0.0;
  m.umbraLeak = m.umbraReceivers > 0 ? leak / static_cast<double>(m.umbraReceivers) : 0.0;
  return m;
}

SoftShadowMetrics averageSoftOverFrames(std::span<const SoftShadowMetrics> frames) {
  SoftShadowMetrics sum;
  double squared = 0.0;
  for (const SoftShadowMetrics& f : frames) {
    const auto w = static_cast<double>(f.receivers);
    sum.receivers += f.receivers;
    sum.visibilityMae += w * f.visibilityMae;
    squared += w * f.visibilityRmse * f.visibilityRmse;
    sum.penumbraMae += static_cast<double>(f.penumbraReceivers) * f.penumbraMae;
    sum.penumbraReceivers += f.penumbraReceivers;
    sum.umbraLeak += static_cast<double>(f.umbraReceivers) * f.umbraLeak;
    sum.umbraReceivers += f.umbraReceivers;
    sum.estimatePenumbra += f.estimatePenumbra;
    sum.truthPenumbra += f.truthPenumbra;
  }
  if (sum.receivers == 0) return SoftShadowMetrics{};
  const auto n = static_cast<double>(sum.receivers);
  sum.visibilityMae /= n;
  sum.visibilityRmse = std::sqrt(squared / n);
  sum.penumbraMae = sum.penumbraReceivers > 0 ? sum.penumbraMae / static_cast<double>(sum.penumbraReceivers) : 0.0;
  sum.umbraLeak = sum.umbraReceivers > 0 ? sum.umbraLeak / static_cast<double>(sum.umbraReceivers) : 0.0;
  return sum;
}

}  // namespace shadowfit
