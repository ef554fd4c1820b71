#include "render/scene_gpu.hpp"

#include <cstddef>

namespace shadowfit {
namespace {

constexpr GLuint kSkinMatricesBinding = 1;  // shaders/common/skinning.glsl
constexpr GLuint kInstancesBinding = 2;     // shaders/mesh.vert

template <typename T>
gl::Buffer immutableBuffer(const std::vector<T>& data, GLbitfield flags = 0) {
  gl::Buffer buffer = gl::createBuffer();
  glNamedBufferStorage(buffer.id(), static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(), flags);
  return buffer;
}

// Attributes 0-2 (position, normal, albedo) sit at the same offsets in both vertex types.
template <typename Vertex>
void describeCommonAttributes(GLuint vao) {
  glVertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, position));
  glVertexArrayAttribFormat(vao, 1, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, normal));
  glVertexArrayAttribFormat(vao, 2, 3, GL_FLOAT, GL_FALSE, offsetof(Vertex, albedo));
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexArrayAttrib(vao, a);
    glVertexArrayAttribBinding(vao, a, 0);
  }
}

}  // namespace

SceneGpu::SceneGpu(const Scene& scene) {
  for (const StaticMeshSet& set : scene.staticMeshes) {
    if (set.mesh.indices.empty() || set.worldFromModel.empty()) continue;
    StaticDraw d;
    d.vertices = immutableBuffer(set.mesh.vertices);
    d.indices = immutableBuffer(set.mesh.indices);
    d.instances = immutableBuffer(set.worldFromModel);
    d.indexCount = static_cast<GLsizei>(set.mesh.indices.size());
    d.instanceCount = static_cast<GLsizei>(set.worldFromModel.size());
    d.vertexArray = gl::createVertexArray();
    const GLuint vao = d.vertexArray.id();
    glVertexArrayVertexBuffer(vao, 0, d.vertices.id(), 0, sizeof(StaticVertex));
    glVertexArrayElementBuffer(vao, d.indices.id());
    describeCommonAttributes<StaticVertex>(vao);
    static_.push_back(std::move(d));
  }
  for (const Character& c : scene.characters) {
    SkinnedDraw d;
    d.vertices = immutableBuffer(c.mesh.vertices);
    d.indices = immutableBuffer(c.mesh.indices);
    d.indexCount = static_cast<GLsizei>(c.mesh.indices.size());
    d.jointCount = static_cast<GLsizeiptr>(c.skeleton.size());
    d.skinMatrices = gl::createBuffer();
    glNamedBufferStorage(d.skinMatrices.id(), d.jointCount * static_cast<GLsizeiptr>(sizeof(glm::mat4)), nullptr,
                         GL_DYNAMIC_STORAGE_BIT);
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
    skinned_.push_back(std::move(d));
  }
}

void SceneGpu::uploadSkinning(const SceneFrame& frame) {
  for (std::size_t i = 0; i < skinned_.size() && i < frame.skinMatrices.size(); ++i) {
    const std::vector<glm::mat4>& m = frame.skinMatrices[i];
    const GLsizeiptr count = std::min(skinned_[i].jointCount, static_cast<GLsizeiptr>(m.size()));
    glNamedBufferSubData(skinned_[i].skinMatrices.id(), 0, count * static_cast<GLsizeiptr>(sizeof(glm::mat4)), m.data());
  }
}

void SceneGpu::drawStatic() const {
  for (const StaticDraw& d : static_) {
    glBindVertexArray(d.vertexArray.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kInstancesBinding, d.instances.id());
    glDrawElementsInstanced(GL_TRIANGLES, d.indexCount, GL_UNSIGNED_INT, nullptr, d.instanceCount);
  }
}

void SceneGpu::drawSkinned() const {
  for (const SkinnedDraw& d : skinned_) {
    glBindVertexArray(d.vertexArray.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kSkinMatricesBinding, d.skinMatrices.id());
    glDrawElements(GL_TRIANGLES, d.indexCount, GL_UNSIGNED_INT, nullptr);
  }
}

}  // namespace shadowfit
