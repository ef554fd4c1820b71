#include "reference/light_disc_samples.hpp"

#include <cmath>

namespace shadowfit {
namespace {

float radicalInverse2(std::uint32_t k) {
  k = (k << 16u) | (k >> 16u);
  k = ((k & 0x55555555u) << 1u) | ((k & 0xAAAAAAAAu) >> 1u);
  k = ((k & 0x33333333u) << 2u) | ((k & 0xCCCCCCCCu) >> 2u);
  k = ((k & 0x0F0F0F0Fu) << 4u) | ((k & 0xF0F0F0F0u) >> 4u);
  k = ((k & 0x00FF00FFu) << 8u) | ((k & 0xFF00FF00u) >> 8u);
  return static_cast<float>(k) * 2.3283064365386963e-10f;  // / 2^32
}

// A well-mixed 32-bit hash (Wellons' lowbias32).
std::uint32_t hash32(std::uint32_t x) {
  x ^= x >> 16u;
  x *= 0x7feb352du;
  x ^= x >> 15u;
  x *= 0x846ca68bu;
  x ^= x >> 16u;
  return x;
}

float fract(float x) { return x - std::floor(x); }

}  // namespace

glm::vec2 concentricDisc(glm::vec2 u) {
  const glm::vec2 a = 2.0f * u - 1.0f;
  if (a.x == 0.0f && a.y == 0.0f) return glm::vec2(0.0f);
  constexpr float kQuarterPi = 0.78539816f;
  float r = 0.0f, theta = 0.0f;
  if (std::abs(a.x) > std::abs(a.y)) {
    r = a.x;
    theta = kQuarterPi * (a.y / a.x);
  } else {
    r = a.y;
    theta = 2.0f * kQuarterPi - kQuarterPi * (a.x / a.y);
  }
  return r * glm::vec2(std::cos(theta), std::sin(theta));
}

void stratifiedDisc(int count, std::uint32_t seed, std::vector<glm::vec2>& out) {
  out.resize(static_cast<std::size_t>(count));
  const std::uint32_t h = hash32(seed * 2654435761u + 0x9e3779b9u);
  const glm::vec2 rotation(static_cast<float>(h & 0xFFFFu) / 65536.0f, static_cast<float>(h >> 16u) / 65536.0f);
  for (int k = 0; k < count; ++k) {
    const glm::vec2 u((static_cast<float>(k) + 0.5f) / static_cast<float>(count), radicalInverse2(static_cast<std::uint32_t>(k)));
    out[static_cast<std::size_t>(k)] = concentricDisc(glm::vec2(fract(u.x + rotation.x), fract(u.y + rotation.y)));
  }
}

}  // namespace shadowfit
