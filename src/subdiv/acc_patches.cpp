#include "subdiv/acc_patches.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace shadowfit::subdiv {
namespace {

// Bernstein polynomials of degree 3 and 2, and the cubic's derivatives, at t.
std::array<double, 4> bernstein3(double t) {
  const double s = 1.0 - t;
  return {s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t};
}
std::array<double, 3> bernstein2(double t) {
  const double s = 1.0 - t;
  return {s * s, 2.0 * t * s, t * t};
}
std::array<double, 4> bernstein3Derivative(double t) {
  const double s = 1.0 - t;
  return {-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t};
}

// sum over i < I, j < J of wu[i] wv[j] p[i + I j].
template <std::size_t I, std::size_t J>
glm::dvec3 tensor(const glm::dvec3* p, const std::array<double, I>& wu, const std::array<double, J>& wv) {
  glm::dvec3 sum(0.0);
  for (std::size_t j = 0; j < J; ++j)
    for (std::size_t i = 0; i < I; ++i) sum += wu[i] * wv[j] * p[i + I * j];
  return sum;
}

// Catmull-Clark's limit tangent at the ring's centre toward its edge neighbour k.
Stencil limitTangent(const OneRing& ring, int k) {
  const int n = static_cast<int>(ring.edge.size());
  const double cosPiN = std::cos(glm::pi<double>() / n);
  const double b = 1.0 / (n * std::sqrt(4.0 + cosPiN * cosPiN));
  const double a = 1.0 / n + b * cosPiN;
  Stencil t;
  for (int i = 0; i < n; ++i) {
    const double angle = glm::pi<double>() * (i - k) / n;
    t = t + a * std::cos(2.0 * angle) * Stencil::vertex(ring.edge[static_cast<std::size_t>(i)]) +
        b * std::cos(2.0 * angle + glm::pi<double>() / n) * Stencil::vertex(ring.face[static_cast<std::size_t>(i)]);
  }
  return t;
}

// What one face corner contributes: the limit position, the interior point and the limit tangents
// toward the face's next and previous corners.
// At a boundary vertex (boundary = true) the limit lies on the boundary's cubic B-spline and the
// rest is the regular case's (the tangents then come from the geometry patch).
struct CornerPoints {
  Stencil limit, interior, towardNext, towardPrevious;
  double valence = 4.0;
  bool boundary = false;
};

CornerPoints cornerPoints(const QuadCage& cage, const CageTopology& topology, int f, int c) {
  const std::array<int, 4>& q = cage.quads[static_cast<std::size_t>(f)];
  const int v = q[static_cast<std::size_t>(c)];
  if (topology.onBoundary(v)) {
    const std::array<int, 2>& along = topology.boundaryNeighbours[static_cast<std::size_t>(v)];
    CornerPoints p;
    p.boundary = true;
    p.limit = (1.0 / 6.0) * (Stencil::vertex(along[0]) + 4.0 * Stencil::vertex(v) + Stencil::vertex(along[1]));
    p.interior = (1.0 / 9.0) * (4.0 * Stencil::vertex(v) +
                                2.0 * (Stencil::vertex(q[static_cast<std::size_t>((c + 1) % 4)]) +
                                       Stencil::vertex(q[static_cast<std::size_t>((c + 3) % 4)])) +
                                Stencil::vertex(q[static_cast<std::size_t>((c + 2) % 4)]));
    return p;
  }
  const OneRing ring = oneRing(cage, topology, f, c);
  const double n = static_cast<double>(ring.edge.size());
  CornerPoints p;
  p.valence = n;
  Stencil edges, faces;
  for (std::size_t i = 0; i < ring.edge.size(); ++i) {
    edges = edges + Stencil::vertex(ring.edge[i]);
    faces = faces + Stencil::vertex(ring.face[i]);
  }
  p.limit = (1.0 / (n * (n + 5.0))) * (n * n * Stencil::vertex(v) + 4.0 * edges + faces);
  p.interior = (1.0 / (n + 5.0)) * (n * Stencil::vertex(v) +
                                    2.0 * (Stencil::vertex(ring.edge[0]) + Stencil::vertex(ring.edge[1])) +
                                    Stencil::vertex(ring.face[0]));
  p.towardNext = limitTangent(ring, 0);
  p.towardPrevious = limitTangent(ring, 1);
  return p;
}

// Slots of the 4 x 4 grid b[i + 4 j] at each corner (0 (0,0), 1 (3,0), 2 (3,3), 3 (0,3)): the
// corner, its interior point, and its edge points toward the next corner and the previous one.
struct CornerSlots {
  int corner, interior, towardNext, towardPrevious;
};
constexpr CornerSlots kSlots[4] = {
    {0 + 4 * 0, 1 + 4 * 1, 1 + 4 * 0, 0 + 4 * 1},
    {3 + 4 * 0, 2 + 4 * 1, 3 + 4 * 1, 2 + 4 * 0},
    {3 + 4 * 3, 2 + 4 * 2, 2 + 4 * 3, 3 + 4 * 2},
    {0 + 4 * 3, 1 + 4 * 2, 0 + 4 * 2, 1 + 4 * 3},
};

// The cross-edge tangents (into the face) at an edge's two inner slots: the geometry patch's, plus
// half of (2 c_a (1 - s) - 2 c_b s) times the along-edge tangent t (quadratic, from a to b).
std::pair<Stencil, Stencil> crossTangents(const std::array<Stencil, 3>& t, const Stencil& d1, const Stencil& d2,
                                          double valenceA, double valenceB) {
  const double ca = std::cos(glm::two_pi<double>() / valenceA), cb = std::cos(glm::two_pi<double>() / valenceB);
  return {d1 + (1.0 / 3.0) * (2.0 * ca * t[1] - cb * t[0]), d2 + (1.0 / 3.0) * (ca * t[2] - 2.0 * cb * t[1])};
}

}  // namespace

Stencil operator+(const Stencil& a, const Stencil& b) {
  Stencil sum;
  sum.terms.reserve(a.terms.size() + b.terms.size());
  std::size_t i = 0, j = 0;
  while (i < a.terms.size() || j < b.terms.size()) {
    if (j == b.terms.size() || (i < a.terms.size() && a.terms[i].first < b.terms[j].first)) {
      sum.terms.push_back(a.terms[i++]);
    } else if (i == a.terms.size() || b.terms[j].first < a.terms[i].first) {
      sum.terms.push_back(b.terms[j++]);
    } else {
      sum.terms.emplace_back(a.terms[i].first, a.terms[i].second + b.terms[j].second);
      ++i;
      ++j;
    }
  }
  return sum;
}

Stencil operator*(double w, const Stencil& a) {
  Stencil scaled = a;
  for (auto& term : scaled.terms) term.second *= w;
  return scaled;
}

Stencil operator-(const Stencil& a, const Stencil& b) { return a + (-1.0) * b; }

glm::dvec3 Stencil::apply(const std::vector<glm::dvec3>& positions) const {
  glm::dvec3 p(0.0);
  for (const auto& [index, weight] : terms) p += weight * positions[static_cast<std::size_t>(index)];
  return p;
}

glm::dvec3 BezierPatch::position(double u, double v) const { return tensor<4, 4>(b.data(), bernstein3(u), bernstein3(v)); }
glm::dvec3 BezierPatch::derivativeU(double u, double v) const {
  return tensor<4, 4>(b.data(), bernstein3Derivative(u), bernstein3(v));
}
glm::dvec3 BezierPatch::derivativeV(double u, double v) const {
  return tensor<4, 4>(b.data(), bernstein3(u), bernstein3Derivative(v));
}
glm::dvec3 BezierPatch::normal(double u, double v) const {
  const glm::dvec3 n = glm::cross(derivativeU(u, v), derivativeV(u, v));
  const double length = glm::length(n);
  return length > 0.0 ? n / length : glm::dvec3(0.0);
}

glm::dvec3 AccPatch::tangentU(double u, double v) const { return tensor<3, 4>(tu.data(), bernstein2(u), bernstein3(v)); }
glm::dvec3 AccPatch::tangentV(double u, double v) const { return tensor<4, 3>(tv.data(), bernstein3(u), bernstein2(v)); }
glm::dvec3 AccPatch::normal(double u, double v) const {
  const glm::dvec3 n = glm::cross(tangentU(u, v), tangentV(u, v));
  const double length = glm::length(n);
  return length > 0.0 ? n / length : glm::dvec3(0.0);
}

std::vector<AccStencils> accPatchStencils(const QuadCage& cage) {
  const CageTopology topology = analyseCage(cage);
  const int faces = static_cast<int>(cage.quads.size());
  // Every face corner's points first: the edge points need the interior points across.
  std::vector<std::array<CornerPoints, 4>> corners(static_cast<std::size_t>(faces));
  for (int f = 0; f < faces; ++f)
    for (int c = 0; c < 4; ++c) corners[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] = cornerPoints(cage, topology, f, c);
  auto at = [&](int f, int c) -> const CornerPoints& {
    return corners[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)];
  };

  std::vector<AccStencils> patches(static_cast<std::size_t>(faces));
  for (int f = 0; f < faces; ++f) {
    AccStencils& p = patches[static_cast<std::size_t>(f)];
    const auto fi = static_cast<std::size_t>(f);
    for (int c = 0; c < 4; ++c) {
      const auto ci = static_cast<std::size_t>(c);
      const CornerPoints& here = at(f, c);
      const CornerSlots& s = kSlots[ci];
      p.b[static_cast<std::size_t>(s.corner)] = here.limit;
      p.b[static_cast<std::size_t>(s.interior)] = here.interior;
      // Toward the next corner: edge c; the face across has this corner's vertex at acrossCorner.
      // On a boundary edge, the boundary B-spline's own Bezier point instead.
      const std::array<int, 4>& q = cage.quads[fi];
      const Stencil v = Stencil::vertex(q[ci]);
      p.b[static_cast<std::size_t>(s.towardNext)] =
          topology.across[fi][ci] < 0 ? (1.0 / 3.0) * (2.0 * v + Stencil::vertex(q[(ci + 1) % 4]))
                                      : 0.5 * (here.interior + at(topology.across[fi][ci], topology.acrossCorner[fi][ci]).interior);
      // Toward the previous corner: edge c - 1, which the face across runs from this vertex.
      const auto previousEdge = static_cast<std::size_t>((c + 3) % 4);
      p.b[static_cast<std::size_t>(s.towardPrevious)] =
          topology.across[fi][previousEdge] < 0
              ? (1.0 / 3.0) * (2.0 * v + Stencil::vertex(q[previousEdge]))
              : 0.5 * (here.interior +
                       at(topology.across[fi][previousEdge], (topology.acrossCorner[fi][previousEdge] + 3) % 4).interior);
    }
    const std::array<Stencil, 16>& b = p.b;
    // The tangent patches' middle column and row: the geometry patch's derivatives.
    for (int j = 0; j < 4; ++j) p.tu[static_cast<std::size_t>(1 + 3 * j)] = 3.0 * (b[static_cast<std::size_t>(2 + 4 * j)] - b[static_cast<std::size_t>(1 + 4 * j)]);
    for (int i = 0; i < 4; ++i) p.tv[static_cast<std::size_t>(i + 4)] = 3.0 * (b[static_cast<std::size_t>(i + 8)] - b[static_cast<std::size_t>(i + 4)]);
    // Corners: the limit tangents (at a boundary vertex the geometry patch's), signed along +u and +v.
    auto tangent = [&](int c, bool towardNext) {
      const CornerPoints& corner = at(f, c);
      if (!corner.boundary) return towardNext ? corner.towardNext : corner.towardPrevious;
      const CornerSlots& s = kSlots[c];
      return 3.0 * (b[static_cast<std::size_t>(towardNext ? s.towardNext : s.towardPrevious)] - b[static_cast<std::size_t>(s.corner)]);
    };
    const CornerPoints &c0 = at(f, 0), &c1 = at(f, 1), &c2 = at(f, 2), &c3 = at(f, 3);
    p.tu[0] = tangent(0, true);
    p.tv[0] = tangent(0, false);
    p.tu[2] = -1.0 * tangent(1, false);
    p.tv[3] = tangent(1, true);
    p.tu[2 + 9] = -1.0 * tangent(2, true);
    p.tv[3 + 8] = -1.0 * tangent(2, false);
    p.tu[0 + 9] = tangent(3, false);
    p.tv[0 + 8] = -1.0 * tangent(3, true);
    // The cross tangents of each edge, from a = corner k to b = corner k + 1: the along-edge
    // tangent oriented a -> b, the geometry's derivatives into the face at the inner slots.
    const double n0 = c0.valence, n1 = c1.valence, n2 = c2.valence, n3 = c3.valence;
    auto [e0x1, e0x2] = crossTangents({p.tu[0], p.tu[1], p.tu[2]}, 3.0 * (b[1 + 4] - b[1]), 3.0 * (b[2 + 4] - b[2]), n0, n1);
    p.tv[1] = e0x1;
    p.tv[2] = e0x2;
    auto [e1x1, e1x2] = crossTangents({p.tv[3], p.tv[3 + 4], p.tv[3 + 8]}, 3.0 * (b[2 + 4] - b[3 + 4]),
                                      3.0 * (b[2 + 8] - b[3 + 8]), n1, n2);
    p.tu[2 + 3] = -1.0 * e1x1;
    p.tu[2 + 6] = -1.0 * e1x2;
    auto [e2x1, e2x2] = crossTangents({-1.0 * p.tu[2 + 9], -1.0 * p.tu[1 + 9], -1.0 * p.tu[0 + 9]},
                                      3.0 * (b[2 + 8] - b[2 + 12]), 3.0 * (b[1 + 8] - b[1 + 12]), n2, n3);
    p.tv[2 + 8] = -1.0 * e2x1;
    p.tv[1 + 8] = -1.0 * e2x2;
    auto [e3x1, e3x2] = crossTangents({-1.0 * p.tv[0 + 8], -1.0 * p.tv[0 + 4], -1.0 * p.tv[0]},
                                      3.0 * (b[1 + 8] - b[0 + 8]), 3.0 * (b[1 + 4] - b[0 + 4]), n3, n0);
    p.tu[0 + 6] = e3x1;
    p.tu[0 + 3] = e3x2;
  }
  return patches;
}

std::vector<AccPatch> accPatches(const QuadCage& cage) {
  const std::vector<AccStencils> stencils = accPatchStencils(cage);
  std::vector<AccPatch> patches(stencils.size());
  for (std::size_t f = 0; f < stencils.size(); ++f) {
    for (std::size_t k = 0; k < 16; ++k) patches[f].geometry.b[k] = stencils[f].b[k].apply(cage.positions);
    for (std::size_t k = 0; k < 12; ++k) {
      patches[f].tu[k] = stencils[f].tu[k].apply(cage.positions);
      patches[f].tv[k] = stencils[f].tv[k].apply(cage.positions);
    }
  }
  return patches;
}

std::vector<BezierPatch> accGeometryPatches(const QuadCage& cage) {
  std::vector<BezierPatch> geometry;
  for (const AccPatch& p : accPatches(cage)) geometry.push_back(p.geometry);
  return geometry;
}

}  // namespace shadowfit::subdiv
