/// @file
/// The light types the fit serves: a directional sun (orthographic shadow map), a spot light
/// (perspective shadow map) and a point light (six perspective faces of a cube).
#pragma once

#include <glm/glm.hpp>

namespace shadowfit {

/// Which light the shadow map serves.
enum class LightType {
  Sun,   ///< directional: an orthographic shadow map
  Spot,  ///< a cone from a point: a perspective shadow map
  /// light in every direction from a point: six 90-degree perspective faces, one layer each of
  /// a six-layer set (layer k looks along +x, -x, +y, -y, +z, -z for k = 0..5)
  Point,
};

/// A light as the fit needs it (and the testbed shades with).
struct Light {
  LightType type = LightType::Sun;  ///< sun, spot or point
  /// Direction the light travels (from the light into the scene), world space, unit length.
  glm::vec3 wsDirection{0.0f, -1.0f, 0.0f};
  /// Spot and point: the light's position; spot only: the half-angle of its cone in radians (the light falls
  /// off smoothly from innerHalfAngle to outerHalfAngle; the shadow frustum covers the outer cone).
  glm::vec3 wsPosition{0.0f, 10.0f, 0.0f};
  float innerHalfAngle = 0.45f;  ///< spot: full intensity inside this half-angle (radians)
  float outerHalfAngle = 0.55f;  ///< spot: no light beyond this half-angle (radians)
  glm::vec3 color{1.0f};         ///< linear RGB
  float intensity = 1.0f;        ///< scales color
  /// Spot and point: the distance beyond which the light reaches nothing (KHR_lights_punctual's
  /// range); 0 for unbounded (the sun, and local lights without a range).
  float range = 0.0f;
  /// The light's size, for soft shadows (ShadowFilter pcss, and the area-light truth): the sun's
  /// angular diameter in radians (the real sun's is about 0.0093), a spot's or point's radius in
  /// metres (a sphere). 0 is a point or a perfectly parallel light: hard shadows.
  float size = 0.0f;
};

/// The light's size as the radius of its disc: for the sun the tan of half its angular diameter
/// (its directions one unit away; the diameter capped at 0.5 rad), for a spot or point light its
/// radius in metres; 0 for a size that is 0, negative or not finite (LightTransform::lightSize,
/// the area-light truth's disc).
float lightDiscRadius(const Light& light);

/// "sun", "spot" or "point".
const char* toString(LightType type);

}  // namespace shadowfit
