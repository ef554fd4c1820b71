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
  // As the GPU passes read it (shadowfit/alpha_cutout.glsl): level 0, bilinear between the four
  // texel centres around the point, GL_REPEAT's wrap (glTF's v runs down the image from its top
  // row, as the texture's rows do).
  const glm::vec2 texels = (uv - glm::floor(uv)) * glm::vec2(width_, height_) - 0.5f;
  const glm::vec2 first = glm::floor(texels), weight = texels - first;
  auto at = [this](float column, float row) {
    const int c = (static_cast<int>(column) % width_ + width_) % width_, r = (static_cast<int>(row) % height_ + height_) % height_;
    return static_cast<float>(alpha_[static_cast<std::size_t>(r) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(c)]);
  };
  const float top = glm::mix(at(first.x, first.y), at(first.x + 1.0f, first.y), weight.x);
  const float bottom = glm::mix(at(first.x, first.y + 1.0f), at(first.x + 1.0f, first.y + 1.0f), weight.x);
  return factorAlpha_ * glm::mix(top, bottom, weight.y) / 255.0f;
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
