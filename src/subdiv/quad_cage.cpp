#include "subdiv/quad_cage.hpp"

#include <cstdint>
#include <stdexcept>
#include <unordered_map>

namespace shadowfit::subdiv {
namespace {

std::uint64_t edgeKey(int from, int to) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(from)) << 32) | static_cast<std::uint32_t>(to);
}


}  // namespace

namespace {

// A vertex's number as the cage's file counts (from cage.firstNumber), for messages.
std::string vertexNumber(const QuadCage& cage, int i) { return std::to_string(i + cage.firstNumber); }

std::invalid_argument fanError(const QuadCage& cage, int v) {
  return std::invalid_argument("vertex " + vertexNumber(cage, v) + "'s faces form more than one fan (a non-manifold vertex)");
}

using DirectedEdges = std::unordered_map<std::uint64_t, std::pair<int, int>>;

// Every directed edge once: where it is (face, corner of its first vertex); faces checked.
DirectedEdges directedEdges(const QuadCage& cage) {
  const int vertices = static_cast<int>(cage.positions.size());
  const int faces = static_cast<int>(cage.quads.size());
  auto number = [&cage](int i) { return vertexNumber(cage, i); };
  auto edgeName = [&number](int a, int b) { return "edge " + number(a) + "-" + number(b); };
  DirectedEdges directed;
  directed.reserve(static_cast<std::size_t>(4 * faces));
  for (int f = 0; f < faces; ++f) {
    const std::array<int, 4>& q = cage.quads[static_cast<std::size_t>(f)];
    for (int c = 0; c < 4; ++c) {
      if (q[c] < 0 || q[c] >= vertices)
        throw std::invalid_argument("face " + number(f) + " names vertex " + number(q[c]) + " of " +
                                    std::to_string(vertices));
      for (int d = 0; d < c; ++d)
        if (q[c] == q[d]) throw std::invalid_argument("face " + number(f) + " repeats vertex " + number(q[c]));
    }
    for (int c = 0; c < 4; ++c)
      if (!directed.emplace(edgeKey(q[c], q[(c + 1) % 4]), std::pair{f, c}).second)
        throw std::invalid_argument(edgeName(q[c], q[(c + 1) % 4]) +
                                    " runs the same way in two faces (inconsistent orientation or a non-manifold edge)");
  }
  return directed;
}

// The boundary edges at each vertex (out, in) and where its outgoing one starts (face, corner).
struct CageBoundary {
  std::vector<std::array<int, 2>> edges;
  std::vector<std::pair<int, int>> start;
};

// The faces across every edge, the valences and the boundary neighbours.
CageTopology linkFaces(const QuadCage& cage, const DirectedEdges& directed, CageBoundary& boundary) {
  const int vertices = static_cast<int>(cage.positions.size());
  const int faces = static_cast<int>(cage.quads.size());
  CageTopology t;
  t.across.assign(static_cast<std::size_t>(faces), {});
  t.acrossCorner.assign(static_cast<std::size_t>(faces), {});
  t.valence.assign(static_cast<std::size_t>(vertices), 0);
  t.boundaryNeighbours.assign(static_cast<std::size_t>(vertices), {-1, -1});
  std::vector<std::array<int, 2>>& boundaryEdges = boundary.edges;
  std::vector<std::pair<int, int>>& boundaryStart = boundary.start;
  boundaryEdges.assign(static_cast<std::size_t>(vertices), {0, 0});
  boundaryStart.assign(static_cast<std::size_t>(vertices), {-1, -1});
  for (int f = 0; f < faces; ++f) {
    const std::array<int, 4>& q = cage.quads[static_cast<std::size_t>(f)];
    for (int c = 0; c < 4; ++c) {
      const int v = q[c], next = q[(c + 1) % 4];
      const auto fi = static_cast<std::size_t>(f), ci = static_cast<std::size_t>(c);
      ++t.valence[static_cast<std::size_t>(v)];
      const auto other = directed.find(edgeKey(next, v));
      if (other == directed.end()) {  // a boundary edge, v -> next
        t.across[fi][ci] = t.acrossCorner[fi][ci] = -1;
        if (++boundaryEdges[static_cast<std::size_t>(v)][0] > 1 || ++boundaryEdges[static_cast<std::size_t>(next)][1] > 1)
          throw fanError(cage, boundaryEdges[static_cast<std::size_t>(v)][0] > 1 ? v : next);
        t.boundaryNeighbours[static_cast<std::size_t>(v)][0] = next;
        t.boundaryNeighbours[static_cast<std::size_t>(next)][1] = v;
        boundaryStart[static_cast<std::size_t>(v)] = {f, c};
        continue;
      }
      const auto [g, cornerOfNext] = other->second;
      t.across[fi][ci] = g;
      t.acrossCorner[fi][ci] = (cornerOfNext + 1) % 4;  // v in g
    }
  }
  return t;
}

// Every vertex's faces are one fan: around an interior vertex, walking across the edges returns
  // after all of them; at a boundary vertex, the walk from its outgoing boundary edge across the
  // edges into it reaches its incoming boundary edge after all of them.
void requireOneFanPerVertex(const QuadCage& cage, const CageTopology& t, const CageBoundary& cageBoundary) {
  const int vertices = static_cast<int>(cage.positions.size());
  const int faces = static_cast<int>(cage.quads.size());
  const std::vector<std::array<int, 2>>& boundaryEdges = cageBoundary.edges;
  const std::vector<std::pair<int, int>>& boundaryStart = cageBoundary.start;
  std::vector<bool> walked(static_cast<std::size_t>(vertices), false);
  for (int f = 0; f < faces; ++f) {
    for (int c = 0; c < 4; ++c) {
      const int v = cage.quads[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)];
      const auto vi = static_cast<std::size_t>(v);
      if (walked[vi]) continue;
      walked[vi] = true;
      if (boundaryEdges[vi][0] != boundaryEdges[vi][1]) throw fanError(cage, v);
      const bool boundary = boundaryEdges[vi][0] == 1;
      int steps = 0, g = boundary ? boundaryStart[vi].first : f, k = boundary ? boundaryStart[vi].second : c;
      const int startFace = g, startCorner = k;
      while (steps <= t.valence[vi]) {
        ++steps;
        // On across the edge into v from the corner before: that face runs v -> that corner.
        const auto into = static_cast<std::size_t>((k + 3) % 4);
        const int nextFace = t.across[static_cast<std::size_t>(g)][into];
        if (nextFace < 0) break;  // the incoming boundary edge
        k = (t.acrossCorner[static_cast<std::size_t>(g)][into] + 3) % 4;
        g = nextFace;
        if (g == startFace && k == startCorner) break;
      }
      if (steps != t.valence[vi]) throw fanError(cage, v);
    }
  }
}

}  // namespace

CageTopology analyseCage(const QuadCage& cage) {
  const int vertices = static_cast<int>(cage.positions.size());
  if (cage.quads.empty()) throw std::invalid_argument("the cage has no faces");
  CageBoundary boundary;
  const CageTopology t = linkFaces(cage, directedEdges(cage), boundary);
  // Before the walks: each face at a vertex of valence n builds a patch from all n of its
  // neighbours, so the work around it grows as n^2 (valence 2000 took 90 s and 1.8 GB).
  for (int v = 0; v < vertices; ++v)
    if (t.valence[static_cast<std::size_t>(v)] > kMaxCageValence)
      throw std::invalid_argument("vertex " + vertexNumber(cage, v) + " is in " + std::to_string(t.valence[static_cast<std::size_t>(v)]) +
                                  " faces, over the limit of " + std::to_string(kMaxCageValence));
  requireOneFanPerVertex(cage, t, boundary);
  for (int v = 0; v < vertices; ++v)
    if (t.valence[static_cast<std::size_t>(v)] == 0)
      throw std::invalid_argument("vertex " + vertexNumber(cage, v) + " is in no face");
  return t;
}

OneRing oneRing(const QuadCage& cage, const CageTopology& topology, int f, int c) {
  OneRing ring;
  if (topology.onBoundary(cage.quads[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)]))
    throw std::logic_error("oneRing() walks around interior vertices only");
  const int v = cage.quads[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)];
  const int n = topology.valence[static_cast<std::size_t>(v)];
  for (int i = 0; i < n; ++i) {
    const std::array<int, 4>& q = cage.quads[static_cast<std::size_t>(f)];
    ring.edge.push_back(q[static_cast<std::size_t>((c + 1) % 4)]);
    ring.face.push_back(q[static_cast<std::size_t>((c + 2) % 4)]);
    // On across the edge into v from the previous corner: that face runs v -> previous corner,
    // so v sits one corner before where the edge's first vertex does.
    const auto into = static_cast<std::size_t>((c + 3) % 4);
    const int next = topology.across[static_cast<std::size_t>(f)][into];
    c = (topology.acrossCorner[static_cast<std::size_t>(f)][into] + 3) % 4;
    f = next;
  }
  return ring;
}

}  // namespace shadowfit::subdiv
