// A Catmull-Clark control cage of quads and the topology its patches need: for each face the
// faces across its four edges, for each vertex its valence and the sums of its one-ring (the
// edge neighbours and the faces' opposite corners). GL-free; positions in double (the patches are
// built once per topology and pose on the CPU).
//
// Served so far: closed, consistently oriented, manifold quad meshes (every edge shared by two
// faces that run it in opposite directions, every vertex's faces one fan). Boundaries and faces
// other than quads are refused with a message naming the edge or face (issue 16 adds them).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <string>
#include <vector>

namespace shadowfit::subdiv {

struct QuadCage {
  std::vector<glm::dvec3> positions;
  std::vector<std::array<int, 4>> quads;  // counter-clockwise seen from outside
};

struct CageTopology {
  // across[f][k]: the face on the other side of edge k of face f (from corner k to corner k + 1),
  // and acrossCorner[f][k] the corner of that face where this edge's first vertex sits.
  std::vector<std::array<int, 4>> across;
  std::vector<std::array<int, 4>> acrossCorner;
  std::vector<int> valence;                   // faces (= edges) around each vertex
  std::vector<glm::dvec3> edgeNeighbourSum;   // sum of the vertices one edge away
  std::vector<glm::dvec3> oppositeCornerSum;  // sum of the faces' corners opposite the vertex
};

// Throws std::invalid_argument naming the first problem: an index out of range, a degenerate
// quad, an edge used twice in one direction, a boundary edge, a vertex whose faces form more than
// one fan, an unused vertex.
CageTopology analyseCage(const QuadCage& cage);

}  // namespace shadowfit::subdiv
