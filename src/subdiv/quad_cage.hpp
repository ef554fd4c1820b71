// A Catmull-Clark control cage of quads and the topology its patches need: for each face the
// faces across its four edges, for each vertex its valence and, on a boundary, its two boundary
// neighbours, and each interior face corner's one-ring in order. GL-free; positions in double
// (the patches' stencils are built once per topology).
//
// Served: consistently oriented, manifold quad meshes, closed or with boundaries (an interior edge
// shared by two faces that run it in opposite directions, a boundary edge by one; every vertex's
// faces one fan, closed around an interior vertex, open between two boundary edges at a boundary
// one). Anything else is refused with a message naming the edge, face or vertex.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <string>
#include <vector>

namespace shadowfit::subdiv {

// The most faces around one cage vertex. Real cages' poles have 3 to 8 (a quad-capped cylinder's a
// few dozen); patch building is quadratic in it, so a hostile file's single vertex of valence
// thousands would take minutes and gigabytes.
inline constexpr int kMaxCageValence = 64;

struct QuadCage {
  std::vector<glm::dvec3> positions;
  std::vector<std::array<int, 4>> quads;  // counter-clockwise seen from outside
  int firstNumber = 0;  // how analyseCage's messages number faces and vertices (1: as OBJ files do)
};

struct CageTopology {
  // across[f][k]: the face on the other side of edge k of face f (from corner k to corner k + 1),
  // -1 on a boundary, and acrossCorner[f][k] the corner of that face where this edge's first vertex
  // sits.
  std::vector<std::array<int, 4>> across;
  std::vector<std::array<int, 4>> acrossCorner;
  std::vector<int> valence;  // faces around each vertex (its edges, for an interior one)
  // For a boundary vertex: the vertex its outgoing boundary edge leads to, and the one its incoming
  // boundary edge comes from; {-1, -1} for an interior vertex.
  std::vector<std::array<int, 2>> boundaryNeighbours;

  bool onBoundary(int v) const { return boundaryNeighbours[static_cast<std::size_t>(v)][0] >= 0; }
};

// Throws std::invalid_argument naming the first problem: an index out of range, a degenerate
// quad, an edge used twice in one direction, a vertex whose faces form more than one fan, an
// unused vertex.
CageTopology analyseCage(const QuadCage& cage);

// The one-ring of the interior vertex at corner c of face f, in order around it: edge[i] its i-th
// edge neighbour and face[i] the corner opposite it in the face between edge[i] and edge[i + 1].
// It starts in face f: edge[0] is f's next corner, face[0] its opposite one, edge[1] its previous
// one.
struct OneRing {
  std::vector<int> edge;
  std::vector<int> face;
};
OneRing oneRing(const QuadCage& cage, const CageTopology& topology, int f, int c);

}  // namespace shadowfit::subdiv
