/// @file
/// The two light types the thesis' techniques serve: a directional sun (orthographic shadow map)
/// and a spot light (perspective shadow map).
#pragma once

#include <glm/glm.hpp>

namespace shadowfit {

/// Which light the shadow map serves.
enum class LightType {
  Sun,   ///< directional: an orthographic shadow map
  Spot,  ///< a cone from a point: a perspective shadow map
};

/// A light as the fit needs it (and the testbed shades with).
struct Light {
  LightType type = LightType::Sun;  ///< sun or spot
  /// Direction the light travels (from the light into the scene), world space, unit length.
  glm::vec3 wsDirection{0.0f, -1.0f, 0.0f};
  /// Spot only: the light's position, and the half-angle of its cone in radians (the light falls
  /// off smoothly from innerHalfAngle to outerHalfAngle; the shadow frustum covers the outer cone).
  glm::vec3 wsPosition{0.0f, 10.0f, 0.0f};
  float innerHalfAngle = 0.45f;  ///< spot: full intensity inside this half-angle (radians)
  float outerHalfAngle = 0.55f;  ///< spot: no light beyond this half-angle (radians)
  glm::vec3 color{1.0f};         ///< linear RGB
  float intensity = 1.0f;        ///< scales color
};

/// "sun" or "spot".
const char* toString(LightType type);

}  // namespace shadowfit
