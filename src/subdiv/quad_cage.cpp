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

CageTopology analyseCage(const QuadCage& cage) {
  const int vertices = static_cast<int>(cage.positions.size());
  auto number = [&cage](int i) { return std::to_string(i + cage.firstNumber); };
  auto edgeName = [&number](int a, int b) { return "edge " + number(a) + "-" + number(b); };
  const int faces = static_cast<int>(cage.quads.size());
  if (faces == 0) throw std::invalid_argument("the cage has no faces");
  // Every directed edge once: where it is (face, corner of its first vertex).
  std::unordered_map<std::uint64_t, std::pair<int, int>> directed;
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

  CageTopology t;
  t.across.assign(static_cast<std::size_t>(faces), {});
  t.acrossCorner.assign(static_cast<std::size_t>(faces), {});
  t.valence.assign(static_cast<std::size_t>(vertices), 0);
  for (int f = 0; f < faces; ++f) {
    const std::array<int, 4>& q = cage.quads[static_cast<std::size_t>(f)];
    for (int c = 0; c < 4; ++c) {
      const int v = q[c], next = q[(c + 1) % 4];
      const auto other = directed.find(edgeKey(next, v));
      if (other == directed.end())
        throw std::invalid_argument(edgeName(v, next) + " is a boundary (one face): boundaries are not served yet");
      const auto [g, cornerOfNext] = other->second;
      t.across[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] = g;
      t.acrossCorner[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)] = (cornerOfNext + 1) % 4;  // v in g
      ++t.valence[static_cast<std::size_t>(v)];
    }
  }
  // Every vertex's faces are one fan: walking across the edges around it returns after all of them.
  std::vector<bool> walked(static_cast<std::size_t>(vertices), false);
  for (int f = 0; f < faces; ++f) {
    for (int c = 0; c < 4; ++c) {
      const int v = cage.quads[static_cast<std::size_t>(f)][static_cast<std::size_t>(c)];
      if (walked[static_cast<std::size_t>(v)]) continue;
      walked[static_cast<std::size_t>(v)] = true;
      int steps = 0, g = f, k = c;
      do {
        const int nextFace = t.across[static_cast<std::size_t>(g)][static_cast<std::size_t>(k)];
        k = t.acrossCorner[static_cast<std::size_t>(g)][static_cast<std::size_t>(k)];
        g = nextFace;
        ++steps;
      } while ((g != f || k != c) && steps <= t.valence[static_cast<std::size_t>(v)]);
      if (steps != t.valence[static_cast<std::size_t>(v)])
        throw std::invalid_argument("vertex " + number(v) + "'s faces form more than one fan (a non-manifold vertex)");
    }
  }
  for (int v = 0; v < vertices; ++v)
    if (t.valence[static_cast<std::size_t>(v)] == 0) throw std::invalid_argument("vertex " + number(v) + " is in no face");
  return t;
}

OneRing oneRing(const QuadCage& cage, const CageTopology& topology, int f, int c) {
  OneRing ring;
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
