#include "lamp_truth.hpp"

#include <algorithm>
#include <cmath>

namespace {

// The segment from `from` to `to` passes through the box (the slab test).
bool segmentHitsBox(const glm::vec3& from, const glm::vec3& to, const glm::vec3& lo, const glm::vec3& hi) {
  const glm::vec3 d = to - from;
  float t0 = 0.0f, t1 = 1.0f;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-12f) {
      if (from[a] < lo[a] || from[a] > hi[a]) return false;
      continue;
    }
    float near = (lo[a] - from[a]) / d[a], far = (hi[a] - from[a]) / d[a];
    if (near > far) std::swap(near, far);
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1) return false;
  }
  return true;
}

// The surface's normal at p: the ground's, or the box face p lies on.
glm::vec3 normalAt(const glm::vec3& p, const glm::vec3& lo, const glm::vec3& hi) {
  if (p.y < 1e-3f) return {0.0f, 1.0f, 0.0f};
  glm::vec3 n(0.0f);
  float best = 1e9f;
  for (int a = 0; a < 3; ++a)
    for (float side : {-1.0f, 1.0f}) {
      const float gap = std::abs(p[a] - (side < 0.0f ? lo[a] : hi[a]));
      if (gap < best) {
        best = gap;
        n = glm::vec3(0.0f);
        n[a] = side;
      }
    }
  return n;
}

}  // namespace

LampAgreement checkLampShadows(const std::vector<float>& depth, const std::vector<std::uint32_t>& bits, int width, int height,
                               const glm::mat4& clipFromWorld, const std::vector<ExampleLamp>& lamps, const glm::vec3& boxMin,
                               const glm::vec3& boxMax) {
  const glm::mat4 worldFromClip = glm::inverse(clipFromWorld);
  LampAgreement out;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
      if (depth[i] >= 1.0f) continue;
      const glm::vec4 ndc((x + 0.5f) / width * 2.0f - 1.0f, (y + 0.5f) / height * 2.0f - 1.0f, depth[i], 1.0f);
      const glm::vec4 w = worldFromClip * ndc;
      const glm::vec3 p = glm::vec3(w) / w.w, n = normalAt(p, boxMin, boxMax);
      for (std::size_t k = 0; k < lamps.size(); ++k) {
        const ExampleLamp& lamp = lamps[k];
        const glm::vec3 d = lamp.position - p;
        const float dist = glm::length(d);
        const glm::vec3 l = d / std::max(dist, 1e-6f);
        const bool receiver = dist < lamp.range && glm::dot(n, l) > 0.0f && glm::dot(-l, lamp.direction) > lamp.cosOuter;
        const bool gpuReceiver = (bits[i] >> (2 * k)) & 1u, gpuShadowed = (bits[i] >> (2 * k + 1)) & 1u;
        if (receiver != gpuReceiver) ++out.receiverMismatch;
        if (!receiver || !gpuReceiver) continue;
        ++out.receivers;
        const bool shadowed = segmentHitsBox(p + n * 1e-3f, lamp.position, boxMin, boxMax);
        out.shadowed += shadowed ? 1 : 0;
        if (shadowed != gpuShadowed) ++out.disagreements;
      }
    }
  return out;
}
