#include "reference/lamp_metrics.hpp"

#include "reference/shadow_metrics.hpp"

#include <shadowfit/light_fit.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace shadowfit {
namespace {

double percentile(std::vector<float>& values, double q) {
  if (values.empty()) return 0.0;
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(q * static_cast<double>(values.size())));
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
  return values[k];
}

// The counts of f added into sum (not the percentiles).
void addCounts(LampMetrics& sum, const LampMetrics& f) {
  sum.receivers += f.receivers;
  sum.falseLit += f.falseLit;
  sum.falseShadow += f.falseShadow;
  sum.truthShadowed += f.truthShadowed;
  sum.served += f.served;
  sum.undersampled += f.undersampled;
  sum.grazing += f.grazing;
  sum.grazingErrors += f.grazingErrors;
}

// The world point where pixel (x, y)'s centre ray meets the plane through p with normal n.
std::optional<glm::vec3> onPlane(const glm::mat4& worldFromClip, int x, int y, int width, int height, const glm::vec3& p,
                                 const glm::vec3& n) {
  const glm::vec2 ndc((static_cast<float>(x) + 0.5f) / static_cast<float>(width) * 2.0f - 1.0f,
                      1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(height) * 2.0f);
  const glm::vec4 a = worldFromClip * glm::vec4(ndc, 0.0f, 1.0f), b = worldFromClip * glm::vec4(ndc, 1.0f, 1.0f);
  const glm::vec3 origin = glm::vec3(a) / a.w, direction = glm::vec3(b) / b.w - origin;
  const float along = glm::dot(n, direction);
  if (std::abs(along) < 1e-12f) return std::nullopt;
  return origin + direction * (glm::dot(n, p - origin) / along);
}

// Slot texel coordinates of a world point in slot view `view` of side `size`.
glm::vec2 texelOf(const LampView& view, int size, const glm::vec3& q) {
  const glm::vec4 clip = view.clipFromWorld * glm::vec4(q, 1.0f);
  return (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * static_cast<float>(size);
}

// r = sqrt(|det J|) at pixel (x, y) in the slot that serves lamp k there.
float texelsPerPixel(const LampSamples& s, const glm::mat4& worldFromClip, int x, int y, const LampSlot& slot,
                     const LampView& view) {
  const std::size_t i = s.index(x, y);
  const glm::vec3 p(s.position[i]), n(s.normal[i]);
  const std::optional<glm::vec3> px = onPlane(worldFromClip, x + 1, y, s.width, s.height, p, n);
  const std::optional<glm::vec3> py = onPlane(worldFromClip, x, y + 1, s.width, s.height, p, n);
  if (!px || !py) return 0.0f;
  const glm::vec2 t = texelOf(view, slot.size, p);
  const glm::vec2 dx = texelOf(view, slot.size, *px) - t, dy = texelOf(view, slot.size, *py) - t;
  return std::sqrt(std::abs(dx.x * dy.y - dx.y * dy.x));
}

}  // namespace

LampFrameMetrics measureLamps(const LampSamples& s, std::span<const std::uint64_t> truthLit, std::span<const Light> lamps,
                              const LampLayout& layout, std::span<const LampView> views) {
  const std::size_t count = std::min<std::size_t>(lamps.size(), 64);
  LampFrameMetrics m;
  m.perLamp.resize(count);
  std::vector<std::vector<float>> density(count);
  const glm::mat4 worldFromClip = glm::inverse(s.clipFromWorld);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const std::size_t i = s.index(x, y);
      const std::uint64_t receives = s.receives[i];
      if (receives == 0) continue;
      for (std::size_t k = 0; k < count; ++k) {
        if ((receives >> k & 1u) == 0) continue;
        LampMetrics& l = m.perLamp[k];
        const bool testLit = (s.lit[i] >> k & 1u) != 0, truth = (truthLit[i] >> k & 1u) != 0;
        ++l.receivers;
        l.truthShadowed += truth ? 0 : 1;
        l.falseLit += testLit && !truth ? 1 : 0;
        l.falseShadow += !testLit && truth ? 1 : 0;
        const glm::vec3 p(s.position[i]);
        if (glm::dot(glm::vec3(s.normal[i]), glm::normalize(lamps[k].wsPosition - p)) < kGrazingNdotL) {
          ++l.grazing;
          l.grazingErrors += testLit != truth ? 1 : 0;
        }
        const int face = lamps[k].type == LightType::Point ? cubeFaceOf(glm::vec3(s.position[i]) - lamps[k].wsPosition) : 0;
        const int served = layout.faceSlots[k][static_cast<std::size_t>(face)];
        if (served < 0) continue;
        const std::size_t slot = static_cast<std::size_t>(served);
        // Outside the slot's view (fit-atlas +shadowed's crop): lit by policy, never sampled.
        const glm::vec4 c = views[slot].clipFromWorld * glm::vec4(glm::vec3(s.position[i]), 1.0f);
        if (c.w <= 0.0f || std::abs(c.x) > c.w || std::abs(c.y) > c.w) continue;
        ++l.served;
        const float r = texelsPerPixel(s, worldFromClip, x, y, layout.slots[slot], views[slot]);
        l.undersampled += r < 1.0f ? 1 : 0;
        density[k].push_back(r);
      }
    }
  std::vector<float> all;
  for (std::size_t k = 0; k < count; ++k) {
    LampMetrics& l = m.perLamp[k];
    all.insert(all.end(), density[k].begin(), density[k].end());
    l.texelsPerPixelP05 = percentile(density[k], 0.05);
    l.texelsPerPixelP50 = percentile(density[k], 0.5);
    addCounts(m.total, l);
  }
  m.total.texelsPerPixelP05 = percentile(all, 0.05);
  m.total.texelsPerPixelP50 = percentile(all, 0.5);
  return m;
}

namespace {

void addInto(LampMetrics& sum, const LampMetrics& f, double& p05, double& p50) {
  addCounts(sum, f);
  p05 += f.texelsPerPixelP05 * static_cast<double>(f.served);
  p50 += f.texelsPerPixelP50 * static_cast<double>(f.served);
}

void finish(LampMetrics& sum, double p05, double p50) {
  if (sum.served == 0) return;
  sum.texelsPerPixelP05 = p05 / static_cast<double>(sum.served);
  sum.texelsPerPixelP50 = p50 / static_cast<double>(sum.served);
}

}  // namespace

LampFrameMetrics averageLampFrames(std::span<const LampFrameMetrics> frames) {
  LampFrameMetrics out;
  if (frames.empty()) return out;
  const std::size_t lamps = frames.front().perLamp.size();
  out.perLamp.resize(lamps);
  for (std::size_t k = 0; k < lamps; ++k) {
    double p05 = 0.0, p50 = 0.0;
    for (const LampFrameMetrics& f : frames) addInto(out.perLamp[k], f.perLamp[k], p05, p50);
    finish(out.perLamp[k], p05, p50);
  }
  double p05 = 0.0, p50 = 0.0;
  for (const LampFrameMetrics& f : frames) addInto(out.total, f.total, p05, p50);
  finish(out.total, p05, p50);
  return out;
}

}  // namespace shadowfit
