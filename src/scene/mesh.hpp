// Triangle meshes as the renderer and the ray tracer both consume them: indexed, world or
// bind-pose space, with per-vertex albedo (linear RGB) and a texture coordinate for the mesh's
// material (glTF's TEXCOORD_0; the built-in shapes leave it at 0 and have no texture).
#pragma once

#include <shadowfit/bounds.hpp>

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace shadowfit {

struct StaticVertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec3 albedo;
  glm::vec2 texcoord{0.0f};
};

// Skinned by up to four joints; weights sum to 1.
struct SkinnedVertex {
  glm::vec3 position;  // bind pose
  glm::vec3 normal;
  glm::vec3 albedo;
  glm::u16vec4 joints;
  glm::vec4 weights;
  glm::vec2 texcoord{0.0f};
};

// The base colour of a surface: albedo = vertex albedo x factor x texture (glTF's
// pbrMetallicRoughness base colour; the rest of PBR is out of a shadow testbed's scope).
struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};  // linear RGBA
  int baseColorTexture = -1;        // index into Scene::textures, -1 for none
};

// An 8-bit RGBA image, sRGB-encoded colour; the GPU samples it mipmapped.
struct TextureImage {
  std::string name;
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4, top row first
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
