#include "reference/shadow_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace shadowfit {
namespace {

// A filtered factor counts as lit from 1/2 up; point sampling gives 0 or 1.
bool testSaysLit(const PixelSamples& samples, std::size_t i) { return samples.shadow[i].x >= 0.5f; }

double percentile(std::vector<float>& values, double q) {
  if (values.empty()) return 0.0;
  const auto k = static_cast<std::size_t>(std::floor(q * static_cast<double>(values.size() - 1)));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

}  // namespace

std::vector<ShadowError> classifyErrors(const PixelSamples& samples, const std::vector<Truth>& truth) {
  std::vector<ShadowError> errors(truth.size(), ShadowError::None);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] == Truth::NotReceiver || !samples.isReceiver(i)) continue;
    const bool lit = testSaysLit(samples, i);
    if (lit && truth[i] == Truth::Shadowed) errors[i] = ShadowError::FalseLit;
    if (!lit && truth[i] == Truth::Lit) errors[i] = ShadowError::FalseShadow;
  }
  return errors;
}

std::vector<std::uint8_t> nearTruthBoundary(const PixelSamples& samples, const std::vector<Truth>& truth, int radius) {
  const int w = samples.width, h = samples.height;
  std::vector<std::uint8_t> boundary(truth.size(), 0), near(truth.size(), 0);
  auto receiverTruth = [&](int x, int y) {
    return (x < 0 || y < 0 || x >= w || y >= h) ? Truth::NotReceiver : truth[samples.index(x, y)];
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const Truth t = receiverTruth(x, y);
      if (t == Truth::NotReceiver) continue;
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const Truth n = receiverTruth(x + dx, y + dy);
        if (n != Truth::NotReceiver && n != t) boundary[samples.index(x, y)] = 1;
      }
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!boundary[samples.index(x, y)]) continue;
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
          if (receiverTruth(x + dx, y + dy) != Truth::NotReceiver) near[samples.index(x + dx, y + dy)] = 1;
    }
  return near;
}

ShadowMetrics measureShadows(const PixelSamples& samples, const std::vector<Truth>& truth) {
  ShadowMetrics m;
  const std::vector<std::uint8_t> nearEdge = nearTruthBoundary(samples, truth, 2);
  double factorError = 0.0, edgeError = 0.0;
  std::int64_t falseLit = 0, falseShadow = 0, undersampled = 0, served = 0, grazingErrors = 0;
  std::vector<float> texelsPerPixel;
  const std::vector<ShadowError> errors = classifyErrors(samples, truth);
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] == Truth::NotReceiver || !samples.isReceiver(i)) continue;
    ++m.receivers;
    const double error = std::abs(static_cast<double>(samples.shadow[i].x) - (truth[i] == Truth::Lit ? 1.0 : 0.0));
    factorError += error;
    if (nearEdge[i]) {
      ++m.edgeReceivers;
      edgeError += error;
    }
    falseLit += errors[i] == ShadowError::FalseLit ? 1 : 0;
    falseShadow += errors[i] == ShadowError::FalseShadow ? 1 : 0;
    if (samples.NdotL(i) < kGrazingNdotL) {
      ++m.grazingReceivers;
      grazingErrors += errors[i] != ShadowError::None ? 1 : 0;
    }
    if (!samples.isServed(i)) continue;
    ++served;
    const float r = samples.shadow[i].y;
    const float finite = std::isfinite(r) ? r : 0.0f;
    texelsPerPixel.push_back(finite);
    undersampled += finite < 1.0f ? 1 : 0;
  }
  if (m.receivers == 0) return m;
  const auto n = static_cast<double>(m.receivers);
  m.falseLit = static_cast<double>(falseLit) / n;
  m.falseShadow = static_cast<double>(falseShadow) / n;
  m.mismatch = static_cast<double>(falseLit + falseShadow) / n;
  m.grazingMismatch = m.grazingReceivers > 0 ? static_cast<double>(grazingErrors) / static_cast<double>(m.grazingReceivers) : 0.0;
  m.served = static_cast<double>(served) / n;
  m.factorMae = factorError / n;
  m.edgeMae = m.edgeReceivers > 0 ? edgeError / static_cast<double>(m.edgeReceivers) : 0.0;
  m.undersampled = served > 0 ? static_cast<double>(undersampled) / static_cast<double>(served) : 0.0;
  m.texelsPerPixelP05 = percentile(texelsPerPixel, 0.05);
  m.texelsPerPixelP50 = percentile(texelsPerPixel, 0.50);
  return m;
}

std::vector<TemporalState> classifyTemporal(const PixelSamples& previous, const std::vector<Truth>& previousTruth,
                                            const PixelSamples& current, const std::vector<Truth>& currentTruth) {
  std::vector<TemporalState> states(currentTruth.size(), TemporalState::NotComparable);
  const std::size_t n = currentTruth.size();
  if (!current.hasPrevious() || current.previousShadow.size() != n || current.previousPosition.size() != n ||
      previousTruth.size() != previous.position.size() || previous.position.empty())
    return states;
  const int w = previous.width, h = previous.height;
  for (std::size_t i = 0; i < n; ++i) {
    if (currentTruth[i] == Truth::NotReceiver || !current.isReceiver(i) || current.previousShadow[i].y < 0.5f) continue;
    // Where the previous camera saw this surface point.
    const glm::vec4 clip = previous.clipFromWorld * glm::vec4(glm::vec3(current.previousPosition[i]), 1.0f);
    if (!(clip.w > 0.0f)) continue;
    const float px = (0.5f + 0.5f * clip.x / clip.w) * static_cast<float>(w);
    const float py = (0.5f - 0.5f * clip.y / clip.w) * static_cast<float>(h);  // rows top-down
    if (!(px >= 0.0f && py >= 0.0f && px < static_cast<float>(w) && py < static_cast<float>(h))) continue;
    const std::size_t j = previous.index(static_cast<int>(px), static_cast<int>(py));
    if (!previous.isGeometry(j) || previousTruth[j] != currentTruth[i]) continue;
    const float seenDepth = (previous.clipFromWorld * glm::vec4(glm::vec3(previous.position[j]), 1.0f)).w;
    if (std::abs(seenDepth - clip.w) > kTemporalDepthTolerance * clip.w) continue;  // hidden then
    const bool litNow = testSaysLit(current, i), litBefore = current.previousShadow[i].x >= 0.5f;
    states[i] = litNow == litBefore ? TemporalState::Steady : TemporalState::Flipped;
  }
  return states;
}

void measureTemporalFlips(ShadowMetrics& metrics, const PixelSamples& previous, const std::vector<Truth>& previousTruth,
                          const PixelSamples& current, const std::vector<Truth>& currentTruth) {
  setTemporalFlips(metrics, classifyTemporal(previous, previousTruth, current, currentTruth));
}

void setTemporalFlips(ShadowMetrics& metrics, const std::vector<TemporalState>& states) {
  std::int64_t comparable = 0, flips = 0;
  for (TemporalState s : states) {
    comparable += s != TemporalState::NotComparable ? 1 : 0;
    flips += s == TemporalState::Flipped ? 1 : 0;
  }
  metrics.temporalComparable = comparable;
  metrics.temporalFlips = comparable > 0 ? static_cast<double>(flips) / static_cast<double>(comparable) : 0.0;
  metrics.temporalComparableShare =
      metrics.receivers > 0 ? static_cast<double>(comparable) / static_cast<double>(metrics.receivers) : 0.0;
}

double steepMismatch(const ShadowMetrics& m) {
  const std::int64_t steep = m.receivers - m.grazingReceivers;
  if (steep <= 0) return 0.0;
  const double errors = m.mismatch * static_cast<double>(m.receivers) - m.grazingMismatch * static_cast<double>(m.grazingReceivers);
  return std::max(errors, 0.0) / static_cast<double>(steep);
}

ShadowMetrics averageOverFrames(std::span<const ShadowMetrics> frames) {
  ShadowMetrics sum;
  std::vector<SoftShadowMetrics> soft;
  for (const ShadowMetrics& f : frames) {
    soft.push_back(f.soft);
    const auto w = static_cast<double>(f.receivers);
    sum.receivers += f.receivers;
    sum.mismatch += w * f.mismatch;
    sum.falseLit += w * f.falseLit;
    sum.falseShadow += w * f.falseShadow;
    sum.undersampled += w * f.undersampled;
    sum.served += w * f.served;
    sum.factorMae += w * f.factorMae;
    sum.edgeMae += static_cast<double>(f.edgeReceivers) * f.edgeMae;
    sum.edgeReceivers += f.edgeReceivers;
    sum.grazingMismatch += static_cast<double>(f.grazingReceivers) * f.grazingMismatch;
    sum.grazingReceivers += f.grazingReceivers;
    sum.temporalFlips += static_cast<double>(f.temporalComparable) * f.temporalFlips;
    sum.temporalComparable += f.temporalComparable;
    sum.texelsPerPixelP05 += w * f.texelsPerPixelP05;
    sum.texelsPerPixelP50 += w * f.texelsPerPixelP50;
  }
  if (sum.receivers == 0) return ShadowMetrics{};
  const auto n = static_cast<double>(sum.receivers);
  sum.mismatch /= n;
  sum.falseLit /= n;
  sum.falseShadow /= n;
  sum.undersampled /= n;
  sum.served /= n;
  sum.factorMae /= n;
  sum.edgeMae = sum.edgeReceivers > 0 ? sum.edgeMae / static_cast<double>(sum.edgeReceivers) : 0.0;
  sum.grazingMismatch = sum.grazingReceivers > 0 ? sum.grazingMismatch / static_cast<double>(sum.grazingReceivers) : 0.0;
  sum.temporalFlips = sum.temporalComparable > 0 ? sum.temporalFlips / static_cast<double>(sum.temporalComparable) : 0.0;
  sum.temporalComparableShare = static_cast<double>(sum.temporalComparable) / n;
  sum.texelsPerPixelP05 /= n;
  sum.texelsPerPixelP50 /= n;
  sum.soft = averageSoftOverFrames(soft);
  return sum;
}

}  // namespace shadowfit
