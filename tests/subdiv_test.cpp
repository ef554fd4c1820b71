// The ACC geometry patches (src/subdiv) against OpenSubdiv's exact Catmull-Clark limit surface:
// exact where every corner is regular, corners on the limit everywhere, watertight shared edges,
// and the cages the builder refuses.
#include "subdiv/acc_patches.hpp"

#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

namespace shadowfit::subdiv {
namespace {

using namespace OpenSubdiv;

// OpenSubdiv's limit positions of the cage at (face, u, v) for quads (Ptex face = face index).
struct Point {
  glm::dvec3 p{0.0};
  void Clear(void* = nullptr) { p = glm::dvec3(0.0); }
  void AddWithWeight(const Point& src, double weight) { p += weight * src.p; }
};

std::unique_ptr<Far::TopologyRefiner> refinerOf(int vertexCount, const std::vector<std::vector<int>>& polygons) {
  std::vector<int> sizes;
  std::vector<Far::Index> indices;
  for (const std::vector<int>& face : polygons) {
    sizes.push_back(static_cast<int>(face.size()));
    indices.insert(indices.end(), face.begin(), face.end());
  }
  Far::TopologyDescriptor descriptor;
  descriptor.numVertices = vertexCount;
  descriptor.numFaces = static_cast<int>(polygons.size());
  descriptor.numVertsPerFace = sizes.data();
  descriptor.vertIndicesPerFace = indices.data();
  using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
  // Boundary edges sharp, boundary corners smooth: Embree's default (RTC_SUBDIVISION_MODE_SMOOTH_BOUNDARY).
  Sdc::Options options;
  options.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  return std::unique_ptr<Far::TopologyRefiner>(Factory::Create(descriptor, Factory::Options(Sdc::SCHEME_CATMARK, options)));
}

std::unique_ptr<Far::TopologyRefiner> refinerOf(const QuadCage& cage) {
  std::vector<std::vector<int>> polygons;
  for (const std::array<int, 4>& q : cage.quads) polygons.emplace_back(q.begin(), q.end());
  return refinerOf(static_cast<int>(cage.positions.size()), polygons);
}

// One Catmull-Clark step of the cage (OpenSubdiv's): the same limit surface, its extraordinary
// vertices now isolated among regular ones.
QuadCage refinedOnce(const std::vector<glm::dvec3>& positions, const std::vector<std::vector<int>>& polygons) {
  std::unique_ptr<Far::TopologyRefiner> refiner = refinerOf(static_cast<int>(positions.size()), polygons);
  refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(1));
  const Far::TopologyLevel& level = refiner->GetLevel(1);
  std::vector<Point> coarse(positions.size()), fine(static_cast<std::size_t>(level.GetNumVertices()));
  for (std::size_t i = 0; i < coarse.size(); ++i) coarse[i].p = positions[i];
  Point* destination = fine.data();
  Far::PrimvarRefinerReal<double>(*refiner).Interpolate(1, coarse.data(), destination);
  QuadCage out;
  for (const Point& p : fine) out.positions.push_back(p.p);
  for (int f = 0; f < level.GetNumFaces(); ++f) {
    const Far::ConstIndexArray v = level.GetFaceVertices(f);
    out.quads.push_back({v[0], v[1], v[2], v[3]});
  }
  return out;
}

QuadCage refinedOnce(const QuadCage& cage) {
  std::vector<std::vector<int>> polygons;
  for (const std::array<int, 4>& q : cage.quads) polygons.emplace_back(q.begin(), q.end());
  return refinedOnce(cage.positions, polygons);
}

// OpenSubdiv's limit stencils at (us[k], vs[k]) on every face (Ptex face = face index), after
// `levels` of adaptive isolation, and the cage's points to apply them to.
struct LimitTable {
  std::unique_ptr<const Far::LimitStencilTableReal<double>> table;
  std::vector<Point> control;
};
LimitTable limitTable(const QuadCage& cage, const std::vector<double>& us, const std::vector<double>& vs, int levels) {
  std::unique_ptr<Far::TopologyRefiner> refiner = refinerOf(cage);
  refiner->RefineAdaptive(Far::TopologyRefiner::AdaptiveOptions(levels));
  Far::LimitStencilTableFactoryReal<double>::LocationArrayVec locations(cage.quads.size());
  for (std::size_t f = 0; f < cage.quads.size(); ++f) {
    locations[f].ptexIdx = static_cast<int>(f);
    locations[f].numLocations = static_cast<int>(us.size());
    locations[f].s = us.data();
    locations[f].t = vs.data();
  }
  LimitTable t;
  t.table.reset(Far::LimitStencilTableFactoryReal<double>::Create(*refiner, locations));
  t.control.resize(cage.positions.size());
  for (std::size_t i = 0; i < t.control.size(); ++i) t.control[i].p = cage.positions[i];
  return t;
}

std::vector<glm::dvec3> limitPositions(const QuadCage& cage, const std::vector<double>& us, const std::vector<double>& vs,
                                       int levels = 8) {
  const LimitTable t = limitTable(cage, us, vs, levels);
  std::vector<Point> out(static_cast<std::size_t>(t.table->GetNumStencils()));
  t.table->UpdateValues(t.control.data(), out.data());
  std::vector<glm::dvec3> positions;
  for (const Point& p : out) positions.push_back(p.p);
  return positions;
}

// OpenSubdiv's limit normals at the corners of every face (unit, du x dv).
std::vector<glm::dvec3> limitCornerNormals(const QuadCage& cage) {
  const LimitTable t = limitTable(cage, {0.0, 1.0, 1.0, 0.0}, {0.0, 0.0, 1.0, 1.0}, 10);
  std::vector<Point> du(static_cast<std::size_t>(t.table->GetNumStencils())), dv(du.size());
  t.table->UpdateDerivs(t.control.data(), du.data(), dv.data());
  std::vector<glm::dvec3> normals;
  for (std::size_t k = 0; k < du.size(); ++k) normals.push_back(glm::normalize(glm::cross(du[k].p, dv[k].p)));
  return normals;
}

// A torus of m x n quads: every vertex has valence 4.
QuadCage torus(int m, int n) {
  QuadCage cage;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) {
      const double a = glm::two_pi<double>() * i / m, b = glm::two_pi<double>() * j / n;
      cage.positions.push_back({(2.0 + 0.7 * std::cos(b)) * std::cos(a), 0.7 * std::sin(b), (2.0 + 0.7 * std::cos(b)) * std::sin(a)});
    }
  auto at = [m, n](int i, int j) { return ((j + n) % n) * m + (i + m) % m; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) cage.quads.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
  return cage;
}

// A cube of 6 quads: every vertex has valence 3 (extraordinary).
QuadCage cube() {
  QuadCage cage;
  for (int k = 0; k < 8; ++k) cage.positions.push_back({k & 1 ? 1.0 : -1.0, k & 2 ? 1.0 : -1.0, k & 4 ? 1.0 : -1.0});
  cage.quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return cage;
}

// A pentagonal prism, refined once: valence-5 vertices at the pentagons' centres, valence 3 at the
// prism's corners, regular ones between.
QuadCage refinedPentagonalPrism() {
  std::vector<glm::dvec3> positions;
  for (int k = 0; k < 10; ++k) {
    const double a = glm::two_pi<double>() * (k % 5) / 5.0;
    positions.push_back({std::cos(a), k < 5 ? -0.8 : 0.8, std::sin(a)});
  }
  std::vector<std::vector<int>> polygons{{0, 1, 2, 3, 4}, {9, 8, 7, 6, 5}};
  for (int k = 0; k < 5; ++k) polygons.push_back({k, k + 5, (k + 1) % 5 + 5, (k + 1) % 5});
  return refinedOnce(positions, polygons);
}

// An open, curved sheet of m x n quads: boundary vertices with two faces along its sides (regular
// on a boundary) and one at its four corners.
QuadCage sheet(int m, int n) {
  QuadCage cage;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= m; ++i) {
      const double x = i - 0.5 * m, z = j - 0.5 * n;
      cage.positions.push_back({x, 0.6 * std::sin(0.9 * x) * std::cos(0.7 * z), z});
    }
  auto at = [m](int i, int j) { return j * (m + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) cage.quads.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
  return cage;
}

// A tube open at both ends: every boundary vertex has two faces.
QuadCage openTube(int around, int along) {
  QuadCage cage;
  for (int j = 0; j <= along; ++j)
    for (int i = 0; i < around; ++i) {
      const double a = glm::two_pi<double>() * i / around;
      cage.positions.push_back({std::cos(a) * (1.0 + 0.2 * j), 0.8 * j, std::sin(a) * (1.0 + 0.2 * j)});
    }
  auto at = [around](int i, int j) { return j * around + (i + around) % around; };
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < around; ++i) cage.quads.push_back({at(i, j), at(i, j + 1), at(i + 1, j + 1), at(i + 1, j)});
  return cage;
}

// The sample grid per face.
void grid(int n, std::vector<double>& us, std::vector<double>& vs) {
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      us.push_back(static_cast<double>(i) / n);
      vs.push_back(static_cast<double>(j) / n);
    }
}

TEST(AccPatches, RegularFacesAreTheExactLimitSurface) {
  const QuadCage cage = torus(8, 6);
  const std::vector<BezierPatch> patches = accGeometryPatches(cage);
  ASSERT_EQ(patches.size(), cage.quads.size());
  std::vector<double> us, vs;
  grid(6, us, vs);
  const std::vector<glm::dvec3> limit = limitPositions(cage, us, vs);
  ASSERT_EQ(limit.size(), patches.size() * us.size());
  double worst = 0.0;
  for (std::size_t f = 0; f < patches.size(); ++f)
    for (std::size_t k = 0; k < us.size(); ++k)
      worst = std::max(worst, glm::length(patches[f].position(us[k], vs[k]) - limit[f * us.size() + k]));
  EXPECT_LT(worst, 1e-5);
  // Outward normals for counter-clockwise faces: the torus's centre line is inside.
  const glm::dvec3 p = patches[0].position(0.5, 0.5);
  EXPECT_GT(glm::dot(patches[0].normal(0.5, 0.5), p - 2.0 * glm::normalize(glm::dvec3(p.x, 0.0, p.z))), 0.0);
}

// The largest distance of the patches from the limit surface, and at the patches' corners.
std::pair<double, double> worstErrors(const QuadCage& cage) {
  const std::vector<BezierPatch> patches = accGeometryPatches(cage);
  std::vector<double> us, vs;
  grid(8, us, vs);
  const std::vector<glm::dvec3> limit = limitPositions(cage, us, vs);
  double worstCorner = 0.0, worst = 0.0;
  for (std::size_t f = 0; f < patches.size(); ++f)
    for (std::size_t k = 0; k < us.size(); ++k) {
      const double error = glm::length(patches[f].position(us[k], vs[k]) - limit[f * us.size() + k]);
      worst = std::max(worst, error);
      const bool corner = (us[k] == 0.0 || us[k] == 1.0) && (vs[k] == 0.0 || vs[k] == 1.0);
      if (corner) worstCorner = std::max(worstCorner, error);
    }
  return {worst, worstCorner};
}

// ACC approximates the limit where a face touches an extraordinary vertex. The cube's cage is the
// worst case (every face has four valence-3 corners; its limit surface is about 1.7 m across):
// measured 0.0275 m at most, 0.011 m at the face centres. One Catmull-Clark step isolates the
// corners among regular vertices, as artists' cages mostly are, and halves the patches' size:
// measured 0.0131 m, the error falling with the patches' size.
TEST(AccPatches, ExtraordinaryCornersLieOnTheLimitAndFacesNearIt) {
  const auto [cubeWorst, cubeCorner] = worstErrors(cube());
  EXPECT_LT(cubeCorner, 1e-9);
  EXPECT_GT(cubeWorst, 1e-6) << "the cube's patches cannot all be exact";
  EXPECT_LT(cubeWorst, 0.03);
  const auto [refinedWorst, refinedCorner] = worstErrors(refinedOnce(cube()));
  EXPECT_LT(refinedCorner, 1e-9);
  EXPECT_LT(refinedWorst, 0.6 * cubeWorst);
}

// Faces sharing an edge evaluate to the same points along it (from both sides, in each face's
// own parameterisation): no cracks whatever the tessellation of the edge.
TEST(AccPatches, SharedEdgesAreIdenticalFromBothSides) {
  for (const QuadCage& cage : {cube(), torus(5, 4)}) {
    const std::vector<BezierPatch> patches = accGeometryPatches(cage);
    const CageTopology topology = analyseCage(cage);
    // Edge k of a face runs from corner k to corner k + 1: u or v of 0 or 1.
    auto onEdge = [](const BezierPatch& p, int k, double s) {
      switch (k) {
        case 0: return p.position(s, 0.0);
        case 1: return p.position(1.0, s);
        case 2: return p.position(1.0 - s, 1.0);
        default: return p.position(0.0, 1.0 - s);
      }
    };
    double worst = 0.0;
    for (std::size_t f = 0; f < patches.size(); ++f)
      for (int k = 0; k < 4; ++k) {
        if (topology.across[f][static_cast<std::size_t>(k)] < 0) continue;  // a boundary edge: one face
        if (topology.across[f][static_cast<std::size_t>(k)] < 0) continue;  // a boundary edge: one face
      const auto g = static_cast<std::size_t>(topology.across[f][static_cast<std::size_t>(k)]);
        const int cornerInG = topology.acrossCorner[f][static_cast<std::size_t>(k)];  // this edge's first vertex, in g
        const int edgeInG = (cornerInG + 3) % 4;  // g runs the edge the other way: it ends at that corner
        for (double s = 0.0; s <= 1.0; s += 0.125)
          worst = std::max(worst, glm::length(onEdge(patches[f], k, s) - onEdge(patches[g], edgeInG, 1.0 - s)));
      }
    EXPECT_LT(worst, 1e-12);
  }
}

// The cube without its +y face: the open rim's four vertices have two faces each.
QuadCage openBox() {
  QuadCage cage = cube();
  cage.quads.erase(cage.quads.begin() + 3);  // {2, 6, 7, 3}, the face at y = +1
  return cage;
}

// Whether every corner of face f is regular: valence 4 inside, two faces on a boundary.
bool regularFace(const QuadCage& cage, const CageTopology& t, std::size_t f) {
  for (int v : cage.quads[f]) {
    const int faces = t.valence[static_cast<std::size_t>(v)];
    if (t.onBoundary(v) ? faces != 2 : faces != 4) return false;
  }
  return true;
}

// Boundary edges are sharp and boundary corners smooth (OpenSubdiv's VTX_BOUNDARY_EDGE_ONLY,
// Embree's default): the boundary is the cubic B-spline of its vertices. Faces whose corners are
// all regular are the limit surface exactly (measured 2e-15); every patch corner lies on it (the
// sheet's corner vertices, one face each, 2.3e-7: OpenSubdiv's own evaluation there, 3.6e-6 after
// 8 levels). Measured elsewhere: 0.0076 m at most on the faces at the sheet's corners (1 m quads),
// 0.036 m on the open box (its valence-3 bottom corners, as the closed cube's 0.0275).
TEST(AccPatches, BoundariesFollowTheLimitSurface) {
  for (const QuadCage& cage : {sheet(6, 5), openTube(8, 3), openBox()}) {
    const std::vector<BezierPatch> patches = accGeometryPatches(cage);
    const CageTopology topology = analyseCage(cage);
    std::vector<double> us, vs;
    grid(6, us, vs);
    const std::vector<glm::dvec3> limit = limitPositions(cage, us, vs, 10);
    double regular = 0.0, other = 0.0, corners = 0.0;
    for (std::size_t f = 0; f < patches.size(); ++f)
      for (std::size_t k = 0; k < us.size(); ++k) {
        const double error = glm::length(patches[f].position(us[k], vs[k]) - limit[f * us.size() + k]);
        (regularFace(cage, topology, f) ? regular : other) = std::max(regularFace(cage, topology, f) ? regular : other, error);
        if ((us[k] == 0.0 || us[k] == 1.0) && (vs[k] == 0.0 || vs[k] == 1.0)) corners = std::max(corners, error);
      }
    EXPECT_LT(regular, 1e-5);
    EXPECT_LT(corners, 1e-6);
  }
}

// Edge k of a face runs from corner k to corner k + 1: (u, v) at s along it.
glm::dvec2 onEdge(int k, double s) {
  switch (k) {
    case 0: return {s, 0.0};
    case 1: return {1.0, s};
    case 2: return {1.0 - s, 1.0};
    default: return {0.0, 1.0 - s};
  }
}

// The largest angle (radians) between the normals two faces give at the same points of their
// shared edges, for the tangent patches' normals and the geometry patches' own.
std::pair<double, double> worstEdgeAngles(const QuadCage& cage) {
  const std::vector<AccPatch> patches = accPatches(cage);
  const CageTopology topology = analyseCage(cage);
  auto angle = [](const glm::dvec3& a, const glm::dvec3& b) { return std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)); };
  double tangentPatches = 0.0, geometry = 0.0;
  for (std::size_t f = 0; f < patches.size(); ++f)
    for (int k = 0; k < 4; ++k) {
      if (topology.across[f][static_cast<std::size_t>(k)] < 0) continue;  // a boundary edge: one face
      const auto g = static_cast<std::size_t>(topology.across[f][static_cast<std::size_t>(k)]);
      const int edgeInG = (topology.acrossCorner[f][static_cast<std::size_t>(k)] + 3) % 4;
      for (double s = 0.0; s <= 1.0; s += 0.125) {
        const glm::dvec2 a = onEdge(k, s), b = onEdge(edgeInG, 1.0 - s);
        tangentPatches = std::max(tangentPatches, angle(patches[f].normal(a.x, a.y), patches[g].normal(b.x, b.y)));
        geometry = std::max(geometry, angle(patches[f].geometry.normal(a.x, a.y), patches[g].geometry.normal(b.x, b.y)));
      }
    }
  return {tangentPatches, geometry};
}

// Where every corner is regular the tangent patches are the geometry patch's derivatives.
TEST(AccPatches, TangentPatchesOfRegularFacesAreTheDerivatives) {
  const std::vector<AccPatch> patches = accPatches(torus(8, 6));
  double worst = 0.0;
  for (const AccPatch& p : patches)
    for (double v = 0.0; v <= 1.0; v += 0.25)
      for (double u = 0.0; u <= 1.0; u += 0.25) {
        worst = std::max(worst, glm::length(p.tangentU(u, v) - p.geometry.derivativeU(u, v)));
        worst = std::max(worst, glm::length(p.tangentV(u, v) - p.geometry.derivativeV(u, v)));
      }
  EXPECT_LT(worst, 1e-9);
}

// Across edges at extraordinary vertices (valence 3 and 5) the geometry patches' normals jump; the
// tangent patches' do not. Measured: the geometry's jump is 0.12 rad on the cube, 0.046 refined,
// 0.057 on the prism; the tangent patches' 2e-8 (the resolution of acos near 1).
TEST(AccPatches, TangentPatchNormalsAreContinuousAcrossEveryEdge) {
  const std::pair<QuadCage, bool> cages[] = {{cube(), true},         {refinedOnce(cube()), true}, {refinedPentagonalPrism(), true},
                                              {torus(5, 4), false},  {openBox(), true},           {sheet(4, 3), false}};
  for (const auto& [cage, extraordinary] : cages) {
    const auto [tangentPatches, geometry] = worstEdgeAngles(cage);
    EXPECT_LT(tangentPatches, 1e-6);
    if (extraordinary) {
      EXPECT_GT(geometry, 1e-3) << "the geometry's own normals jump at extraordinary edges";
    }
  }
}

// At the corners the tangent patches hold Catmull-Clark's limit tangents: the normal there is the
// limit surface's, extraordinary or not. Measured 7e-12 on the cube (valence 3); at the prism's
// valence-5 vertices OpenSubdiv's own evaluation converges with its isolation level (3.8e-6 after
// 8 levels, 5.2e-7 after 10).
TEST(AccPatches, CornerNormalsAreTheLimitSurfaces) {
  for (const QuadCage& cage : {cube(), refinedPentagonalPrism()}) {
    const std::vector<AccPatch> patches = accPatches(cage);
    const std::vector<glm::dvec3> limit = limitCornerNormals(cage);
    ASSERT_EQ(limit.size(), 4 * patches.size());
    double worst = 0.0;
    for (std::size_t f = 0; f < patches.size(); ++f)
      for (int c = 0; c < 4; ++c) {
        const glm::dvec2 uv = onEdge(c, 0.0);
        worst = std::max(worst, glm::length(patches[f].normal(uv.x, uv.y) - limit[4 * f + static_cast<std::size_t>(c)]));
      }
    EXPECT_LT(worst, 2e-6);
  }
}

TEST(AccPatches, CagesItCannotServeAreRefusedNamingWhy) {
  auto message = [](const QuadCage& cage) {
    try {
      accGeometryPatches(cage);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // Two quads meeting at one vertex (a bow tie): two fans there.
  QuadCage bowTie;
  for (int k = 0; k < 7; ++k) bowTie.positions.push_back({k, k % 2, 0.0});
  bowTie.quads = {{0, 1, 2, 3}, {0, 4, 5, 6}};
  EXPECT_NE(message(bowTie).find("vertex 0's faces form more than one fan"), std::string::npos) << message(bowTie);
  // A fan around an interior vertex that another face touches from outside it.
  QuadCage pinched = cube();
  pinched.positions.push_back({3.0, 3.0, 3.0});
  pinched.positions.push_back({3.0, 4.0, 3.0});
  pinched.positions.push_back({4.0, 3.0, 3.0});
  pinched.quads.push_back({7, 8, 9, 10});
  EXPECT_NE(message(pinched).find("vertex 7's faces form more than one fan"), std::string::npos) << message(pinched);
  QuadCage flipped = cube();
  std::reverse(flipped.quads[0].begin(), flipped.quads[0].end());
  EXPECT_NE(message(flipped).find("runs the same way in two faces"), std::string::npos) << message(flipped);
  QuadCage badIndex = cube();
  badIndex.quads[2][1] = 99;
  EXPECT_NE(message(badIndex).find("names vertex 99 of 8"), std::string::npos) << message(badIndex);
  QuadCage degenerate = cube();
  degenerate.quads[1] = {4, 5, 5, 6};
  EXPECT_NE(message(degenerate).find("repeats vertex 5"), std::string::npos) << message(degenerate);
  QuadCage extra = cube();
  extra.positions.push_back({5.0, 5.0, 5.0});
  EXPECT_NE(message(extra).find("vertex 8 is in no face"), std::string::npos) << message(extra);
  EXPECT_NE(message(QuadCage{}).find("no faces"), std::string::npos);
}

}  // namespace
}  // namespace shadowfit::subdiv
