/// @file
/// Fitting a light's shadow frustum. This header holds the thesis' baseline (Ch. 2): the frustum
/// fitted to the bounds of the whole scene. The view-adaptive fits (thesis Ch. 3) build on the same
/// LightTransform.
#pragma once

#include <shadowfit/bounds.hpp>
#include <shadowfit/light.hpp>

#include <glm/glm.hpp>

#include <array>

namespace shadowfit {

/// Six identity face crops (LightTransform::faceCrops).
inline std::array<glm::vec4, 6> identityFaceCrops() {
  std::array<glm::vec4, 6> crops;
  crops.fill(glm::vec4(1.0f, 1.0f, 0.0f, 0.0f));
  return crops;
}

/// Where the shadow map sits. Clip space follows glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE):
/// x, y in [-1, 1], depth in [0, 1].
struct LightTransform {
  /// the light's view: looks down -z; for a point light only moves the light to the origin
  /// (each cube face then turns by cubeFaceView)
  glm::mat4 lightFromWorld{1.0f};
  /// orthographic (sun) or perspective (spot; a point light's faces, all alike) projection
  glm::mat4 clipFromLight{1.0f};
  float nearPlane = 0.0f;          ///< distance of the near plane along the light's view axis
  float farPlane = 1.0f;           ///< distance of the far plane along the light's view axis
  /// World-space size of one shadow-map texel at light-view distance d is
  /// texelSizeAt0 + texelSizePerDistance * d, for a map of `resolution` texels per side (a point
  /// light's: before its face's crop, which divides it by min(faceCrops[f].x, faceCrops[f].y)). The
  /// shading pass uses it to scale its bias with the fit.
  float texelSizeAt0 = 0.0f;          ///< the texel size at distance 0 (the sun's only term)
  float texelSizePerDistance = 0.0f;  ///< its growth per unit of distance (the spot's)
  /// The light's size as the soft filter (pcss) reads it: the sun's tan of half its angular
  /// diameter, a local light's radius in metres (Light::size); 0 for a hard light.
  float lightSize = 0.0f;
  bool perspective = false;  ///< spot: perspective projection; sun: orthographic
  bool cubeFaces = false;    ///< point: six faces of clipFromLight, turned by cubeFaceView
  /// Point light: each face's crop to the scene, applied after clipFromLight as
  /// clip.xy * (x, y) + (z, w) * clip.w. A lamp far from the scene sees it in a small part of one
  /// or two faces; cropped there, its scene fit (and S', and the texel size the bias and the keep
  /// test use) spends the face's texels on the scene. Identity (1, 1, 0, 0) where the scene's
  /// bounds reach behind the face's plane or fill it; the crop's size is a power of two of the
  /// face and its corner on a grid of half that size, so that it holds still while the bounds
  /// move a little.
  std::array<glm::vec4, 6> faceCrops{identityFaceCrops()};

  /// The scene fit's clip from world: clipFromLight * lightFromWorld.
  glm::mat4 clipFromWorld() const { return clipFromLight * lightFromWorld; }
};

/// The light's view matrix: looks along light.wsDirection, from light.wsPosition (spot) or from
/// `wsCenter` pulled back to outside a sphere of `radius` (sun). Its up vector is world +y unless
/// the light is within ~8 degrees of vertical, then world -z. A point light's only moves it to the
/// origin (its faces turn by cubeFaceView).
glm::mat4 lightViewMatrix(const Light& light, const glm::vec3& wsCenter, float radius);

/// A point light's cube face k (0..5: looking along +x, -x, +y, -y, +z, -z): the light-centred
/// position `d` turned so that the face looks down -z (x right, y up). Mirrors shadowfitFaceView
/// in shaders/shadowfit/light_space.glsl.
glm::vec3 cubeFaceView(const glm::vec3& d, int face);
/// The face whose frustum holds light-centred direction `d`: its largest component's axis and sign.
int cubeFaceOf(const glm::vec3& d);
/// A point light's faces reach this many texels past 90 degrees on every side, so that a lookup's
/// filter footprint next to a seam (a 9x9 kernel reaches 6 texels) stays inside its own face.
inline constexpr float kCubeSeamTexels = 8.0f;

/// Thesis Ch. 2: the frustum that holds the whole scene. Sun: the light-space box around the
/// scene's bounds. Spot: the cone's outer angle, near/far from the bounds' extent along the view
/// axis (near kept above a small fraction of far so depth precision survives when the light is
/// inside the bounds). Point: six faces of a little more than 90 degrees (kCubeSeamTexels), near/far
/// from the bounds' nearest and farthest view depth in any face. `resolution` is the shadow map's
/// size in texels per side (per face).
LightTransform fitToSceneBounds(const Light& light, const Aabb& wsSceneBounds, int resolution);

}  // namespace shadowfit
