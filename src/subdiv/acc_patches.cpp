#include "subdiv/acc_patches.hpp"

#include <cmath>

namespace shadowfit::subdiv {
namespace {

// Cubic Bernstein polynomials and their derivatives at t.
std::array<double, 4> bernstein(double t) {
  const double s = 1.0 - t;
  return {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
}
std::array<double, 4> bernsteinDerivative(double t) {
  const double s = 1.0 - t;
  return {-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t};
}

glm::dvec3 combine(const std::array<glm::dvec3, 16>& b, const std::array<double, 4>& wu, const std::array<double, 4>& wv) {
  glm::dvec3 p(0.0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) p += wu[static_cast<std::size_t>(i)] * wv[static_cast<std::size_t>(j)] * b[static_cast<std::size_t>(i + 4 * j)];
  return p;
}

// Where each corner's points sit in the 4 x 4 grid (i, j): the corner, its interior point, and its
// edge points toward the next corner and toward the previous one (corners run 0 (0,0), 1 (3,0),
// 2 (3,3), 3 (0,3)).
struct CornerSlots {
  int corner, interior, towardNext, towardPrevious;
};
constexpr CornerSlots kSlots[4] = {
    {0 + 4 * 0, 1 + 4 * 1, 1 + 4 * 0, 0 + 4 * 1},
    {3 + 4 * 0, 2 + 4 * 1, 3 + 4 * 1, 2 + 4 * 0},
    {3 + 4 * 3, 2 + 4 * 2, 2 + 4 * 3, 3 + 4 * 2},
    {0 + 4 * 3, 1 + 4 * 2, 0 + 4 * 2, 1 + 4 * 3},
};

}  // namespace

glm::dvec3 BezierPatch::position(double u, double v) const { return combine(b, bernstein(u), bernstein(v)); }
glm::dvec3 BezierPatch::derivativeU(double u, double v) const { return combine(b, bernsteinDerivative(u), bernstein(v)); }
glm::dvec3 BezierPatch::derivativeV(double u, double v) const { return combine(b, bernstein(u), bernsteinDerivative(v)); }
glm::dvec3 BezierPatch::normal(double u, double v) const {
  const glm::dvec3 n = glm::cross(derivativeU(u, v), derivativeV(u, v));
  const double length = glm::length(n);
  return length > 0.0 ? n / length : glm::dvec3(0.0);
}

std::vector<BezierPatch> accGeometryPatches(const QuadCage& cage) {
  const CageTopology t = analyseCage(cage);
  const std::size_t faces = cage.quads.size();
  auto position = [&](int v) { return cage.positions[static_cast<std::size_t>(v)]; };
  // The interior point of face f at its corner c.
  auto interior = [&](std::size_t f, int c) {
    const std::array<int, 4>& q = cage.quads[f];
    const int v = q[static_cast<std::size_t>(c)];
    const double n = t.valence[static_cast<std::size_t>(v)];
    return (n * position(v) + 2.0 * (position(q[static_cast<std::size_t>((c + 1) % 4)]) + position(q[static_cast<std::size_t>((c + 3) % 4)])) +
            position(q[static_cast<std::size_t>((c + 2) % 4)])) /
           (n + 5.0);
  };
  std::vector<BezierPatch> patches(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    const std::array<int, 4>& q = cage.quads[f];
    for (int c = 0; c < 4; ++c) {
      const auto ci = static_cast<std::size_t>(c);
      const auto v = static_cast<std::size_t>(q[ci]);
      const double n = t.valence[v];
      const CornerSlots& s = kSlots[ci];
      std::array<glm::dvec3, 16>& b = patches[f].b;
      b[static_cast<std::size_t>(s.corner)] =
          (n * n * cage.positions[v] + 4.0 * t.edgeNeighbourSum[v] + t.oppositeCornerSum[v]) / (n * (n + 5.0));
      const glm::dvec3 here = interior(f, c);
      b[static_cast<std::size_t>(s.interior)] = here;
      // Toward the next corner: edge c of this face; the face across has v at acrossCorner.
      const auto g = static_cast<std::size_t>(t.across[f][ci]);
      b[static_cast<std::size_t>(s.towardNext)] = 0.5 * (here + interior(g, t.acrossCorner[f][ci]));
      // Toward the previous corner: edge c - 1 of this face (into v). Across it the other face runs
      // v -> previous corner, so v sits one corner before where that edge's first vertex does.
      const auto previousEdge = static_cast<std::size_t>((c + 3) % 4);
      const auto h = static_cast<std::size_t>(t.across[f][previousEdge]);
      const int vInH = (t.acrossCorner[f][previousEdge] + 3) % 4;
      b[static_cast<std::size_t>(s.towardPrevious)] = 0.5 * (here + interior(h, vInH));
    }
  }
  return patches;
}

}  // namespace shadowfit::subdiv
