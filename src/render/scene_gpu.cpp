#include "render/scene_gpu.hpp"

#include "render/caster_culling.hpp"
#include "render/testbed_shaders.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace shadowfit {
namespace {

constexpr GLuint kSkinMatricesBinding = 1;        // shaders/common/skinning.glsl
constexpr GLuint kInstancesBinding = 2;           // shaders/mesh.vert
constexpr GLuint kPreviousSkinMatricesBinding = 11;  // shaders/common/skinning.glsl (PREVIOUS_POSE)
constexpr GLint kBaseColorFactorLocation = 10;    // shaders/common/alpha_cutout.glsl
constexpr GLuint kBaseColorTextureUnit = 7;       // shaders/common/alpha_cutout.glsl
constexpr GLint kAlphaCutoffLocation = 11;        // shaders/common/alpha_cutout.glsl
constexpr GLuint kVisibleInstancesBinding = 10;   // shaders/mesh.vert (CULLED_CASTERS)
constexpr GLint kVisibleBaseLocation = 23;        // shaders/mesh.vert (CULLED_CASTERS)

// Attributes 0-2 (position, normal, albedo) and 5 (texture coordinate), in both vertex types.
template <typename Vertex>
void describeCommonAttributes(GLuint vao) {
  glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
  glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal));
  glVertexArrayAttribFormat(vao, 2, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, albedo));
  glVertexArrayAttribFormat(vao, 5, 2, GL_FLOAT, GL_FALSE, offsetof(Vertex, texcoord));
  for (GLuint a : {0u, 1u, 2u, 5u}) {
    glEnableVertexArrayAttrib(vao, a);
    glVertexArrayAttribBinding(vao, a, 0);
  }
}

// Mipmapped sRGB texture of an RGBA8 image stored top row first; glTF's texture coordinates put
// (0, 0) at the image's top-left, which is GL's first row, so no flip.
gl::Texture uploadTexture(const TextureImage& image) {
  gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
  const int levels = 1 + static_cast<int>(std::floor(std::log2(std::max(image.width, image.height))));
  glTextureStorage2D(texture.id(), levels, GL_SRGB8_ALPHA8, image.width, image.height);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTextureSubImage2D(texture.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glGenerateTextureMipmap(texture.id());
  return texture;
}

}  // namespace

SceneGpu::SceneGpu(const Scene& scene, bool patches) {
  const TextureImage white{"white", 1, 1, {255, 255, 255, 255}};
  white_ = uploadTexture(white);
  for (const TextureImage& image : scene.textures) textures_.push_back(uploadTexture(image));
  textureSampler_ = gl::createSampler();
  glSamplerParameteri(textureSampler_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glSamplerParameteri(textureSampler_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glSamplerParameteri(textureSampler_.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  glSamplerParameteri(textureSampler_.id(), GL_TEXTURE_WRAP_T, GL_REPEAT);

  for (const StaticMeshSet& set : scene.staticMeshes) {
    if (set.mesh.indices.empty() || set.worldFromModel.empty()) continue;
    StaticDraw d;
    d.vertices = gl::createStorageBuffer(set.mesh.vertices);
    d.indices = gl::createStorageBuffer(set.mesh.indices);
    d.instances = gl::createStorageBuffer(set.worldFromModel);
    d.indexCount = static_cast<GLsizei>(set.mesh.indices.size());
    d.instanceCount = static_cast<GLsizei>(set.worldFromModel.size());
    d.material = material(scene, set.material);
    d.vertexArray = gl::createVertexArray();
    const GLuint vao = d.vertexArray.id();
    glVertexArrayVertexBuffer(vao, 0, d.vertices.id(), 0, sizeof(StaticVertex));
    glVertexArrayElementBuffer(vao, d.indices.id());
    describeCommonAttributes<StaticVertex>(vao);
    static_.push_back(std::move(d));
  }
  // Every character gets a draw (and a skin-matrix buffer), even an empty one, so draw i always
  // takes SceneFrame::skinMatrices[i].
  for (const Character& c : scene.characters) {
    SkinnedDraw d;
    d.vertices = gl::createStorageBuffer(c.mesh.vertices);
    d.indices = gl::createStorageBuffer(c.mesh.indices);
    d.indexCount = static_cast<GLsizei>(c.mesh.indices.size());
    d.jointCount = static_cast<GLsizeiptr>(std::max<std::size_t>(c.jointCount(), 1));
    d.material = material(scene, c.material);
    for (gl::Buffer* buffer : {&d.skinMatrices, &d.previousSkinMatrices})
      *buffer = gl::createStorageBuffer(d.jointCount * static_cast<GLsizeiptr>(sizeof(glm::mat4)), GL_DYNAMIC_STORAGE_BIT);
    d.vertexArray = gl::createVertexArray();
    const GLuint vao = d.vertexArray.id();
    glVertexArrayVertexBuffer(vao, 0, d.vertices.id(), 0, sizeof(SkinnedVertex));
    glVertexArrayElementBuffer(vao, d.indices.id());
    describeCommonAttributes<SkinnedVertex>(vao);
    glVertexArrayAttribIFormat(vao, 3, 4, GL_UNSIGNED_SHORT, offsetof(SkinnedVertex, joints));
    glVertexArrayAttribFormat(vao, 4, 4, GL_FLOAT, GL_FALSE, offsetof(SkinnedVertex, weights));
    for (GLuint a = 3; a < 5; ++a) {
      glEnableVertexArrayAttrib(vao, a);
      glVertexArrayAttribBinding(vao, a, 0);
    }
    if (patches && c.smooth()) d.patches = std::make_unique<SmoothPatchesGpu>(c);
    skinned_.push_back(std::move(d));
  }
  for (std::size_t i = 0; i < skinned_.size(); ++i)
    if (skinned_[i].patches) smooth_.push_back(i);
  if (!smooth_.empty()) {
    const gl::ShaderLibrary shaders = gl::testbedShaderLibrary();
    skinCage_ = shaders.build({{GL_COMPUTE_SHADER, "skin_cage.comp"}});
    patchPoints_ = shaders.build({{GL_COMPUTE_SHADER, "patch_points.comp"}});
    noVertices_ = gl::createVertexArray();
  }
}

int SceneGpu::patchCount() const {
  int count = 0;
  for (std::size_t i : smooth_) count += skinned_[i].patches->patchCount();
  return count;
}

SceneGpu::MaterialGpu SceneGpu::material(const Scene& scene, int index) const {
  MaterialGpu m;
  m.texture = white_.id();
  if (index < 0 || static_cast<std::size_t>(index) >= scene.materials.size()) return m;
  const Material& source = scene.materials[static_cast<std::size_t>(index)];
  m.baseColorFactor = source.baseColorFactor;
  m.alphaCutoff = source.cutoutBelow();
  m.singleSided = !source.doubleSided;
  if (source.baseColorTexture >= 0 && static_cast<std::size_t>(source.baseColorTexture) < textures_.size())
    m.texture = textures_[static_cast<std::size_t>(source.baseColorTexture)].id();
  return m;
}

void SceneGpu::bindMaterial(const MaterialGpu& material) const {
  glUniform4fv(kBaseColorFactorLocation, 1, glm::value_ptr(material.baseColorFactor));
  glBindTextureUnit(kBaseColorTextureUnit, material.texture);
  glBindSampler(kBaseColorTextureUnit, textureSampler_.id());
  glUniform1f(kAlphaCutoffLocation, cutouts_ ? material.alphaCutoff : 0.0f);
  if (cullSingleSided_ && material.singleSided) glEnable(GL_CULL_FACE);  // GL's default: back faces, CCW in front
  else glDisable(GL_CULL_FACE);
}

void SceneGpu::uploadSkinning(const SceneFrame& frame) {
  for (std::size_t i = 0; i < skinned_.size() && i < frame.skinMatrices.size(); ++i) {
    const std::vector<glm::mat4>& m = frame.skinMatrices[i];
    const GLsizeiptr bytes = std::min(skinned_[i].jointCount, static_cast<GLsizeiptr>(m.size())) *
                             static_cast<GLsizeiptr>(sizeof(glm::mat4));
    if (bytes == 0) continue;
    // The pose drawn last becomes the previous one (the first upload is its own previous pose).
    if (uploaded_)
      glCopyNamedBufferSubData(skinned_[i].skinMatrices.id(), skinned_[i].previousSkinMatrices.id(), 0, 0, bytes);
    else
      glNamedBufferSubData(skinned_[i].previousSkinMatrices.id(), 0, bytes, m.data());
    glNamedBufferSubData(skinned_[i].skinMatrices.id(), 0, bytes, m.data());
  }
  uploaded_ = true;
  for (std::size_t i : smooth_) {
    const SkinnedDraw& d = skinned_[i];
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSkinMatricesBinding, d.skinMatrices.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPreviousSkinMatricesBinding, d.previousSkinMatrices.id());
    d.patches->update(skinCage_.id(), patchPoints_.id());
  }
}

void SceneGpu::drawStatic(int copies) const {
  for (const StaticDraw& d : static_) {
    bindMaterial(d.material);
    glBindVertexArray(d.vertexArray.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kInstancesBinding, d.instances.id());
    glDrawElementsInstanced(GL_TRIANGLES, d.indexCount, GL_UNSIGNED_INT, nullptr, d.instanceCount * copies);
  }
  glDisable(GL_CULL_FACE);  // bindMaterial's culling ends with the draws
}

void SceneGpu::drawStaticCulled(const CasterCulling& culling, int layer, GLuint program) const {
  glBindBuffer(GL_DRAW_INDIRECT_BUFFER, culling.commands());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kVisibleInstancesBinding, culling.visible());
  for (std::size_t d = 0; d < static_.size(); ++d) {
    bindMaterial(static_[d].material);
    glBindVertexArray(static_[d].vertexArray.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kInstancesBinding, static_[d].instances.id());
    glProgramUniform1i(program, kVisibleBaseLocation, culling.visibleBase(layer, static_cast<int>(d)));
    glDrawElementsIndirect(GL_TRIANGLES, GL_UNSIGNED_INT,
                           reinterpret_cast<const void*>(culling.commandOffset(layer, static_cast<int>(d))));
  }
  glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
  glDisable(GL_CULL_FACE);  // bindMaterial's culling ends with the draws
}

void SceneGpu::drawStaticListed(GLuint program, GLuint visible, std::span<const glm::ivec2> lists) const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kVisibleInstancesBinding, visible);
  for (std::size_t d = 0; d < static_.size() && d < lists.size(); ++d) {
    if (lists[d].y == 0 || static_[d].indexCount == 0) continue;
    bindMaterial(static_[d].material);
    glBindVertexArray(static_[d].vertexArray.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kInstancesBinding, static_[d].instances.id());
    glProgramUniform1i(program, kVisibleBaseLocation, lists[d].x);
    glDrawElementsInstanced(GL_TRIANGLES, static_[d].indexCount, GL_UNSIGNED_INT, nullptr, lists[d].y);
  }
  glDisable(GL_CULL_FACE);  // bindMaterial's culling ends with the draws
}

void SceneGpu::drawSkinned(int copies) const {
  for (const SkinnedDraw& d : skinned_) {
    if (d.indexCount == 0 || d.patches) continue;
    bindMaterial(d.material);
    glBindVertexArray(d.vertexArray.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSkinMatricesBinding, d.skinMatrices.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kPreviousSkinMatricesBinding, d.previousSkinMatrices.id());
    glDrawElementsInstanced(GL_TRIANGLES, d.indexCount, GL_UNSIGNED_INT, nullptr, copies);
  }
  glDisable(GL_CULL_FACE);  // bindMaterial's culling ends with the draws
}

void SceneGpu::drawSmooth(GLuint program, int copies) const {
  if (smooth_.empty()) return;
  glBindVertexArray(noVertices_.id());
  for (std::size_t i : smooth_) {
    // Smooth characters are opaque, as the truth's subdivision surfaces are (no cut-out test there).
    MaterialGpu opaque = skinned_[i].material;
    opaque.alphaCutoff = 0.0f;
    bindMaterial(opaque);
    skinned_[i].patches->draw(program, copies);
  }
}

}  // namespace shadowfit
