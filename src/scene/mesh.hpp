// Triangle meshes as the renderer and the ray tracer both consume them: indexed, world or
// bind-pose space, with per-vertex albedo (linear RGB).
#pragma once

#include <shadowfit/bounds.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace shadowfit {

struct StaticVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec3 albedo;
};

// Skinned by up to four joints; weights sum to 1.
struct SkinnedVertex {
  glm::vec3 position;  // bind pose
  glm::vec3 normal;
  glm::vec3 albedo;
  glm::u16vec4 joints;
  glm::vec4 weights;
};

template <typename Vertex>
struct MeshData {
  std::vector<Vertex> vertices;
  std::vector<std::uint32_t> indices;  // three per triangle

  std::size_t triangleCount() const { return indices.size() / 3; }
  Aabb bounds() const {
    Aabb box;
    for (const Vertex& v : vertices) box.extend(v.position);
    return box;
  }
  void append(const MeshData& other) {
    const auto base = static_cast<std::uint32_t>(vertices.size());
    vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
    for (std::uint32_t i : other.indices) indices.push_back(base + i);
  }
};

using StaticMesh = MeshData<StaticVertex>;
using SkinnedMesh = MeshData<SkinnedVertex>;

}  // namespace shadowfit
