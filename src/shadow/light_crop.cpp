// Mirror of shaders/shadowfit/light_crop.glsl; keep the two in step, operation for operation.
#include <shadowfit/light_crop.hpp>

#include <algorithm>
#include <bit>

namespace shadowfit {

glm::mat4 LightCrop::matrix() const {
  glm::mat4 m(1.0f);
  m[0][0] = scale.x;
  m[1][1] = scale.y;
  m[2][2] = scale.z;
  m[3] = glm::vec4(bias, 1.0f);
  return m;
}

LightCrop computeLightCrop(const LightBounds& bounds, const CropSettings& settings) {
  LightCrop crop;
  if (bounds.count == 0u) return crop;
  const glm::vec2 lo = glm::clamp(glm::vec2(bounds.min), glm::vec2(-1.0f), glm::vec2(1.0f));
  const glm::vec2 hi = glm::clamp(glm::vec2(bounds.max), glm::vec2(-1.0f), glm::vec2(1.0f));
  const glm::vec2 center = 0.5f * (lo + hi);
  // Padding of p fitted texels on each side: the padded size s' satisfies s' = s + 2 p s' / res.
  const float resolution = static_cast<float>(settings.resolution);
  const float padding = std::clamp(settings.paddingTexels, 0.0f, 0.25f * resolution);
  const glm::vec2 size = glm::max(hi - lo, glm::vec2(settings.minExtent)) * (resolution / (resolution - 2.0f * padding));
  const glm::vec2 cropLo = glm::max(center - 0.5f * size, glm::vec2(-1.0f));
  const glm::vec2 cropHi = glm::min(center + 0.5f * size, glm::vec2(1.0f));
  const glm::vec2 extent = cropHi - cropLo;
  crop.scale = glm::vec3(2.0f / extent.x, 2.0f / extent.y, 1.0f);
  crop.bias = glm::vec3(-(cropHi.x + cropLo.x) / extent.x, -(cropHi.y + cropLo.y) / extent.y, 0.0f);
  if (settings.tightDepth) {
    // 1% of the range plus 1e-4 of the scene fit's depth beyond each end keeps the extreme
    // receivers inside [0, 1]; no clamp to the scene fit's [0, 1], or receivers on its far
    // plane (the ground) would sit on the edge of float precision.
    const float range = std::max(bounds.max.z - bounds.min.z, 0.0f);
    const float margin = 0.01f * range + 1e-4f;
    const float zLo = bounds.min.z - margin;
    const float zHi = bounds.max.z + margin;
    const float zExtent = zHi - zLo;
    crop.scale.z = 1.0f / zExtent;
    crop.bias.z = -zLo / zExtent;
  }
  crop.fitted = true;
  return crop;
}

std::uint32_t orderedBitsFromFloat(float value) {
  const auto bits = std::bit_cast<std::uint32_t>(value);
  return (bits & 0x80000000u) != 0u ? ~bits : (bits | 0x80000000u);
}

float floatFromOrderedBits(std::uint32_t bits) {
  return std::bit_cast<float>((bits & 0x80000000u) != 0u ? (bits & 0x7FFFFFFFu) : ~bits);
}

}  // namespace shadowfit
