// A Catmull-Clark control cage of quads and the topology its patches need: for each face the
// faces across its four edges, for each vertex its valence, and each face corner's one-ring in
// order. GL-free; positions in double (the patches' stencils are built once per topology).
//
// Served so far: closed, consistently oriented, manifold quad meshes (every edge shared by two
// faces that run it in opposite directions, every vertex's faces one fan). Boundaries and faces
// other than quads are refused with a message naming the edge or face.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <string>
#include <vector>

namespace shadowfit::subdiv {

struct QuadCage {
  std::vector<glm::dvec3> positions;
  std::vector<std::array<int, 4>> quads;  // counter-clockwise seen from outside
  int firstNumber = 0;  // how analyseCage's messages number faces and vertices (1: as OBJ files do)
};

struct CageTopology {
  // across[f][k]: the face on the other side of edge k of face f (from corner k to corner k + 1),
  // and acrossCorner[f][k] the corner of that face where this edge's first vertex sits.
  std::vector<std::array<int, 4>> across;
  std::vector<std::array<int, 4>> acrossCorner;
  std::vector<int> valence;  // faces (= edges) around each vertex
};

// Throws std::invalid_argument naming the first problem: an index out of range, a degenerate
// quad, an edge used twice in one direction, a boundary edge, a vertex whose faces form more than
// one fan, an unused vertex.
CageTopology analyseCage(const QuadCage& cage);

// The one-ring of the vertex at corner c of face f, in order around it: edge[i] its i-th edge
// neighbour and face[i] the corner opposite it in the face between edge[i] and edge[i + 1]. It
// starts in face f: edge[0] is f's next corner, face[0] its opposite one, edge[1] its previous one.
struct OneRing {
  std::vector<int> edge;
  std::vector<int> face;
};
OneRing oneRing(const QuadCage& cage, const CageTopology& topology, int f, int c);

}  // namespace shadowfit::subdiv
