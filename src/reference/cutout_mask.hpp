// The truth's alpha test: where shadow rays pass through a cut-out surface (Material::cutsOut,
// glTF's alphaMode MASK and BLEND). Embree calls it as the triangles' occlusion filter.
#pragma once

#include "scene/mesh.hpp"

#include <cstdint>
#include <vector>

namespace shadowfit {

// One mesh's cut-out: its triangles' texture coordinates, the material's alpha factor and cutoff
// and its base-colour texture. A hit at Embree's barycentrics (u, v) of a triangle (the point
// (1 - u - v) p0 + u p1 + v p2) interpolates TEXCOORD_0, wraps it (GL_REPEAT, the renderer's
// sampler) and reads the texture's level 0 bilinearly, exactly as every GPU pass reads it
// (shadowfit/alpha_cutout.glsl), so that the instrument and the technique see one surface; alpha
// = the factor's alpha times the texture's.
class CutoutMask {
 public:
  template <typename Vertex>
  CutoutMask(const MeshData<Vertex>& mesh, const Material& material, const TextureImage* texture);

  // Whether the surface is there (alpha at or above the cutoff) at (u, v) of triangle `triangle`.
  bool opaqueAt(unsigned triangle, float u, float v) const;
  // The alpha at texture coordinate `uv` (wrapped).
  float alphaAt(glm::vec2 uv) const;

 private:
  std::vector<glm::vec2> texcoords_;  // per vertex
  std::vector<std::uint32_t> indices_;
  float factorAlpha_ = 1.0f;
  float below_ = 0.0f;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> alpha_;  // the texture's alpha, top row first; empty: no texture
};

}  // namespace shadowfit
