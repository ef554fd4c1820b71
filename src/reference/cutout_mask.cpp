#include "reference/cutout_mask.hpp"

#include <algorithm>
#include <cmath>

namespace shadowfit {

template <typename Vertex>
CutoutMask::CutoutMask(const MeshData<Vertex>& mesh, const Material& material, const TextureImage* texture)
    : indices_(mesh.indices), factorAlpha_(material.baseColorFactor.a), below_(material.cutoutBelow()) {
  texcoords_.reserve(mesh.vertices.size());
  for (const Vertex& v : mesh.vertices) texcoords_.push_back(v.texcoord);
  if (texture != nullptr && texture->width > 0 && texture->height > 0) {
    width_ = texture->width;
    height_ = texture->height;
    alpha_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
    for (std::size_t i = 0; i < alpha_.size(); ++i) alpha_[i] = texture->rgba[4 * i + 3];
  }
}

template CutoutMask::CutoutMask(const MeshData<StaticVertex>&, const Material&, const TextureImage*);
template CutoutMask::CutoutMask(const MeshData<SkinnedVertex>&, const Material&, const TextureImage*);

float CutoutMask::alphaAt(glm::vec2 uv) const {
  if (alpha_.empty()) return factorAlpha_;
  // GL_REPEAT's wrap, then the texel holding the point (glTF's v runs down the image from its top row).
  const glm::vec2 wrapped = uv - glm::floor(uv);
  const int column = std::clamp(static_cast<int>(std::floor(wrapped.x * static_cast<float>(width_))), 0, width_ - 1);
  const int row = std::clamp(static_cast<int>(std::floor(wrapped.y * static_cast<float>(height_))), 0, height_ - 1);
  const std::size_t texel = static_cast<std::size_t>(row) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(column);
  return factorAlpha_ * static_cast<float>(alpha_[texel]) / 255.0f;
}

bool CutoutMask::opaqueAt(unsigned triangle, float u, float v) const {
  const std::size_t first = 3 * static_cast<std::size_t>(triangle);
  if (first + 2 >= indices_.size()) return true;  // not one of the mesh's triangles: opaque
  const glm::vec2 uv = (1.0f - u - v) * texcoords_[indices_[first]] + u * texcoords_[indices_[first + 1]] +
                       v * texcoords_[indices_[first + 2]];
  const float alpha = alphaAt(uv);
  return !(alpha < below_);  // NaN texture coordinates: opaque
}

}  // namespace shadowfit
