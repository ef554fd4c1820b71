// Approximate Catmull-Clark (ACC) geometry patches (Loop and Schaefer, "Approximating
// Catmull-Clark Subdivision Surfaces with Bicubic Patches", ACM TOG 27(1), 2008): one bicubic
// Bezier patch per quad of the cage, built from the cage's one-rings. Where a face's four corners
// have valence 4 the patch is the Catmull-Clark limit surface exactly (the uniform bicubic B-spline
// in Bezier form); at extraordinary vertices it approximates it, meeting its neighbours with C0
// continuity (shared edges have the same control points: the tessellation is watertight), its
// corners on the limit surface.
//
// For a face corner v of valence n, with e0, e1 the face's edge neighbours of v, f the face's
// corner opposite v, and the sums over v's one-ring:
//   interior point  (n v + 2 (e0 + e1) + f) / (n + 5)
//   edge point      the average of the interior points at v of the two faces sharing the edge
//   corner point    the limit position (n^2 v + 4 sum(e) + sum(f)) / (n (n + 5))
// (ACC's separate tangent patches, which make normals continuous across extraordinary edges,
// come with the rendering; here normals are the geometry patch's.)
#pragma once

#include "subdiv/quad_cage.hpp"

#include <glm/glm.hpp>

#include <array>
#include <vector>

namespace shadowfit::subdiv {

// Control points b[i + 4 j]: i along u (from the face's corner 0 toward corner 1), j along v (from
// corner 0 toward corner 3), the parameterisation of a Ptex quad face (corner 2 at (1, 1)).
struct BezierPatch {
  std::array<glm::dvec3, 16> b;

  glm::dvec3 position(double u, double v) const;
  // d/du and d/dv at (u, v).
  glm::dvec3 derivativeU(double u, double v) const;
  glm::dvec3 derivativeV(double u, double v) const;
  glm::dvec3 normal(double u, double v) const;  // unit, du x dv (outward for counter-clockwise faces)
};

// One patch per quad, in the cage's face order. Throws what analyseCage() throws.
std::vector<BezierPatch> accGeometryPatches(const QuadCage& cage);

}  // namespace shadowfit::subdiv
