/// @file
/// Fitting a light's shadow frustum. This header holds the thesis' baseline (Ch. 2): the frustum
/// fitted to the bounds of the whole scene. The view-adaptive fits (thesis Ch. 3) build on the same
/// LightTransform.
#pragma once

#include <shadowfit/bounds.hpp>
#include <shadowfit/light.hpp>

#include <glm/glm.hpp>

namespace shadowfit {

/// Where the shadow map sits. Clip space follows glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE):
/// x, y in [-1, 1], depth in [0, 1].
struct LightTransform {
  glm::mat4 lightFromWorld{1.0f};  ///< the light's view: looks down -z
  glm::mat4 clipFromLight{1.0f};   ///< orthographic (sun) or perspective (spot) projection
  float nearPlane = 0.0f;          ///< distance of the near plane along the light's view axis
  float farPlane = 1.0f;           ///< distance of the far plane along the light's view axis
  /// World-space size of one shadow-map texel at light-view distance d is
  /// texelSizeAt0 + texelSizePerDistance * d, for a map of `resolution` texels per side. The
  /// shading pass uses it to scale its bias with the fit.
  float texelSizeAt0 = 0.0f;          ///< the texel size at distance 0 (the sun's only term)
  float texelSizePerDistance = 0.0f;  ///< its growth per unit of distance (the spot's)
  bool perspective = false;  ///< spot: perspective projection; sun: orthographic

  /// The scene fit's clip from world: clipFromLight * lightFromWorld.
  glm::mat4 clipFromWorld() const { return clipFromLight * lightFromWorld; }
};

/// The light's view matrix: looks along light.wsDirection, from light.wsPosition (spot) or from
/// `wsCenter` pulled back to outside a sphere of `radius` (sun). Its up vector is world +y unless
/// the light is within ~8 degrees of vertical, then world -z.
glm::mat4 lightViewMatrix(const Light& light, const glm::vec3& wsCenter, float radius);

/// Thesis Ch. 2: the frustum that holds the whole scene. Sun: the light-space box around the
/// scene's bounds. Spot: the cone's outer angle, near/far from the bounds' extent along the view
/// axis (near kept above a small fraction of far so depth precision survives when the light is
/// inside the bounds). `resolution` is the shadow map's size in texels per side.
LightTransform fitToSceneBounds(const Light& light, const Aabb& wsSceneBounds, int resolution);

}  // namespace shadowfit
