// Approximate Catmull-Clark (ACC) patches (Loop and Schaefer, "Approximating Catmull-Clark
// Subdivision Surfaces with Bicubic Patches", ACM TOG 27(1), 2008): per quad of the cage one
// bicubic Bezier geometry patch and two tangent patches, built from the cage's one-rings. Where a
// face's four corners have valence 4 the geometry patch is the Catmull-Clark limit surface exactly
// (the uniform bicubic B-spline in Bezier form) and the tangent patches are its derivatives; at
// extraordinary vertices the geometry patch approximates the limit, meeting its neighbours with C0
// continuity (shared edges have the same control points: the tessellation is watertight), and the
// tangent patches give a normal field that is continuous across every edge.
//
// Geometry, for a face corner v of valence n, with e0, e1 the face's edge neighbours of v, f the
// face's corner opposite v, and the sums over v's one-ring:
//   interior point  (n v + 2 (e0 + e1) + f) / (n + 5)
//   edge point      the average of the interior points at v of the two faces sharing the edge
//   corner point    the limit position (n^2 v + 4 sum(e) + sum(f)) / (n (n + 5))
// Tangents: a corner's tangent toward its ring's edge k is Catmull-Clark's limit tangent mask
//   sum_i a cos(2 pi (i - k) / n) e_i + b cos((2 (i - k) + 1) pi / n) f_i,
//   b = 1 / (n sqrt(4 + cos^2(pi / n))), a = 1 / n + b cos(pi / n),
// so the tangents of the two faces either side of an edge sum to 2 cos(2 pi / n) times the edge's
// own; the cross-edge tangents between the corners are the geometry patch's, corrected by half of
// the linear blend of those two multiples of the along-edge tangent. The two faces' cross tangents
// then sum to a multiple of the shared along-edge tangent everywhere on the edge: both faces give
// the same normal there.
//
// Boundaries (OpenSubdiv's VTX_BOUNDARY_EDGE_ONLY, Embree's smooth boundary): the limit boundary
// is the cubic B-spline of the boundary vertices, so at a boundary vertex the corner point is
// (prev + 4 v + next) / 6, a boundary edge's points are (2 v + w) / 3, the interior point takes the
// regular weights (4 v + 2 (e0 + e1) + f) / 9 and the tangents are the geometry patch's: exactly
// the limit surface where each boundary vertex has two faces, an approximation at boundary
// vertices with one face (corners) or three and more.
//
// Every control point is a fixed weighted sum of cage vertices (a stencil): built once per
// topology, applied to each pose's cage (the renderer does that on the GPU to the skinned cage).
#pragma once

#include "subdiv/quad_cage.hpp"

#include <glm/glm.hpp>

#include <array>
#include <utility>
#include <vector>

namespace shadowfit::subdiv {

// A point as a weighted sum of cage vertices, each vertex once, in increasing order (so that the
// same point built from two faces sums in the same order: bit-identical).
struct Stencil {
  std::vector<std::pair<int, double>> terms;

  static Stencil vertex(int index) { return Stencil{{{index, 1.0}}}; }
  glm::dvec3 apply(const std::vector<glm::dvec3>& positions) const;
};
Stencil operator+(const Stencil& a, const Stencil& b);
Stencil operator-(const Stencil& a, const Stencil& b);
Stencil operator*(double w, const Stencil& a);

// A face's patches. Control points run i along u (from the face's corner 0 toward corner 1) and j
// along v (from corner 0 toward corner 3), the parameterisation of a Ptex quad face (corner 2 at
// (1, 1)): geometry b[i + 4 j] (4 x 4), the u-tangent patch tu[i + 3 j] (quadratic in u, cubic in
// v: d/du) and the v-tangent patch tv[i + 4 j] (cubic in u, quadratic in v: d/dv).
template <typename Point>
struct AccPatchPoints {
  std::array<Point, 16> b;
  std::array<Point, 12> tu, tv;
};
using AccStencils = AccPatchPoints<Stencil>;

struct BezierPatch {
  std::array<glm::dvec3, 16> b;

  glm::dvec3 position(double u, double v) const;
  // d/du and d/dv of the geometry patch at (u, v).
  glm::dvec3 derivativeU(double u, double v) const;
  glm::dvec3 derivativeV(double u, double v) const;
  glm::dvec3 normal(double u, double v) const;  // unit, du x dv (outward for counter-clockwise faces)
};

struct AccPatch {
  BezierPatch geometry;
  std::array<glm::dvec3, 12> tu, tv;

  glm::dvec3 position(double u, double v) const { return geometry.position(u, v); }
  glm::dvec3 tangentU(double u, double v) const;
  glm::dvec3 tangentV(double u, double v) const;
  glm::dvec3 normal(double u, double v) const;  // unit, tangentU x tangentV
};

// One set of stencils per quad, in the cage's face order (positions are not read). Throws what
// analyseCage() throws.
std::vector<AccStencils> accPatchStencils(const QuadCage& cage);
// The stencils applied to the cage's positions.
std::vector<AccPatch> accPatches(const QuadCage& cage);
std::vector<BezierPatch> accGeometryPatches(const QuadCage& cage);

}  // namespace shadowfit::subdiv
