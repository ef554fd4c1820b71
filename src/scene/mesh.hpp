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

// How a material's alpha (base colour factor's times its texture's) cuts its surface (glTF's
// alphaMode): opaque everywhere, cut out below alphaCutoff (MASK), or, for shadows, cut out below
// one half (BLEND: glass and fades cast where they are at least half opaque).
enum class AlphaMode { Opaque, Mask, Blend };

// The base colour of a surface: albedo = vertex albedo x factor x texture (glTF's
// pbrMetallicRoughness base colour; the rest of PBR is out of a shadow testbed's scope), and its
// alpha, which cuts out MASK and BLEND surfaces.
struct Material {
  std::string name;
  glm::vec4 baseColorFactor{1.0f};  // linear RGBA
  int baseColorTexture = -1;        // index into Scene::textures, -1 for none
  AlphaMode alphaMode = AlphaMode::Opaque;
  float alphaCutoff = 0.5f;         // MASK: surface where alpha >= this (glTF's default 0.5)
  // glTF doubleSided: false, the camera passes cull its back faces (shading, the pre-pass, the
  // control texture, the metrics); the light passes draw both sides of every caster, and the truth
  // traces both. The built-in scenes' are double-sided.
  bool doubleSided = true;

  // Whether the surface is cut out anywhere (MASK or BLEND).
  bool cutsOut() const { return alphaMode != AlphaMode::Opaque; }
  // The alpha below which the surface is cut out: the cutoff (MASK), one half (BLEND), 0 (opaque).
  float cutoutBelow() const { return alphaMode == AlphaMode::Mask ? alphaCutoff : alphaMode == AlphaMode::Blend ? 0.5f : 0.0f; }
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
