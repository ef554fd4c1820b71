/// @file
/// The thesis' crop transform T (§3.1, §3.4): the bounding box of the kept pixels in the scene fit's
/// light space, mapped onto the whole shadow map. It is a scale and a bias applied after the scene
/// fit's projection:  clip.xyz' = clip.xyz * scale + bias * clip.w.
/// computeLightCrop() here and shadowfitComputeCrop() in shaders/shadowfit/light_crop.glsl are the
/// same function; tests check that they agree.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace shadowfit {

/// The reduction's result, in the scene fit's normalized light coordinates: x, y in [-1, 1],
/// depth in [0, 1] (projective NDC depth, or linear depth for LightDepth::Linear).
struct LightBounds {
  glm::vec3 min{0.0f};  ///< smallest x, y, depth of the kept pixels
  glm::vec3 max{0.0f};  ///< largest x, y, depth of the kept pixels
  std::uint32_t count = 0;  ///< pixels that contributed; 0 means "fall back to the scene fit"
};

/// What computeLightCrop() needs besides the bounds.
struct CropSettings {
  int resolution = 2048;       ///< of the fitted shadow map
  float paddingTexels = 2.0f;  ///< margin kept around the box, in fitted texels (filter footprint + 1)
  bool tightDepth = false;     ///< also crop depth to the box's z extent (§3.4)
  float minExtent = 1.0f / 128.0f;  ///< smallest crop width/height in scene-fit units (of 2): caps magnification
};

/// The crop T: fitted = sceneFit * scale + bias (x, y in NDC, z depth), applied after the scene
/// fit's projection.
struct LightCrop {
  glm::vec3 scale{1.0f};  ///< per axis
  glm::vec3 bias{0.0f};   ///< per axis, in the scene fit's NDC (times w for clip space)
  bool fitted = false;  ///< false: the identity crop of the fallback

  /// The crop as a matrix to left-multiply a clip-space position with.
  glm::mat4 matrix() const;
};

/// The crop that maps `bounds` (with the padding and the minimum extent of `settings`) onto the
/// whole map; the identity (fitted false) when bounds.count is 0. The GPU's fit pass runs the same
/// function (shadowfitComputeCrop).
LightCrop computeLightCrop(const LightBounds& bounds, const CropSettings& settings);

/// Floats as order-preserving unsigned integers, so atomicMin/atomicMax on uints give float min/max.
std::uint32_t orderedBitsFromFloat(float value);
/// The inverse of orderedBitsFromFloat().
float floatFromOrderedBits(std::uint32_t bits);

}  // namespace shadowfit
