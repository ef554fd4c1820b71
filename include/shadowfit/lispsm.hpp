#pragma once
/// \file
/// Light-space perspective shadow maps (LiSPSM; Wimmer, Scherzer and Purgathofer 2004), the warp
/// Filament ships by default, as a peer technique ("lispsm", FitTechnique::Lispsm) for the sun.
///
/// The sun's orthographic map spends its texels evenly over the light's view, while the camera
/// needs them densest near itself. LiSPSM keeps the light's view but adds a perspective warp P in
/// it: P looks along the camera's view direction projected onto the plane across the light, so
/// the light's rays (across P's view) stay parallel, and near receivers take more of the map. The
/// map's axes are P's image x and P's depth; the light's depth is P's image y. P's projection
/// centre sits n before the focus body B (the camera frustum inside the scene fit's box), with the
/// paper's n = (z_n + sqrt(z_n z_f)) / sin(gamma) from B's nearest and farthest view depths and the
/// angle gamma between the view and the light. As the view turns toward the light (gamma -> 0) n
/// grows without bound and P tends to the orthographic map; below sin(gamma) = 0.02 the warp is
/// left out (`warped` false): the uniform map of B, LiSPSM's documented fallback.
#include <shadowfit/light_fit.hpp>

#include <glm/glm.hpp>

#include <vector>

namespace shadowfit {

/// What lispsmWarp computes for one frame.
struct LispsmWarp {
  /// Replaces the scene fit's clipFromLight: light view -> clip (x, y: the map, z: depth in
  /// [0, 1], w: P's depth). The map holds B; nearer casters clamp to depth 0 (GL_DEPTH_CLAMP).
  glm::mat4 clipFromLight{1.0f};
  bool warped = false;    ///< false: the uniform (orthographic) map of B
  float n = 0.0f;         ///< P's near distance (from its centre to B); 0 when not warped
  float sinGamma = 0.0f;  ///< sine of the angle between the camera's view and the light's direction
  bool empty = true;      ///< B is empty (the camera sees none of the scene fit's box): the scene fit
};

/// The warp of the sun's scene fit `sceneFit` (orthographic, not cube faces) for the camera
/// `cameraClipFromWorld` (depth 0..1, as glClipControl's GL_ZERO_TO_ONE).
LispsmWarp lispsmWarp(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld);

/// The focus body's vertices in the scene fit's light view: the corners and edge crossings of
/// the camera frustum inside the scene fit's box (both convex, so B is their hull); empty when
/// they do not meet.
std::vector<glm::dvec3> lispsmFocusBody(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld);

}  // namespace shadowfit
