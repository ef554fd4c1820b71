#include "render/caster_culling.hpp"
#include "render/testbed_shaders.hpp"

#include "gl/shader_library.hpp"

namespace shadowfit {
namespace {

constexpr GLuint kInstancesBinding = 8;   // shaders/cull_casters.comp
constexpr GLuint kCommandsBinding = 9;
constexpr GLuint kVisibleBinding = 10;
constexpr GLuint kFirstsBinding = 11;
constexpr GLint kCountsLocation = 0;

struct InstanceBoundsGpu {
  glm::vec4 wsMin, wsMax;
};

}  // namespace

CasterCulling::CasterCulling(const Scene& scene, const LightFitter& fitter)
    : layers_(fitter.layerCount()), lightBinding_(fitter.settings().bindings.lightBlock) {
  std::vector<InstanceBoundsGpu> bounds;
  std::vector<Command> commands;
  for (const StaticMeshSet& set : scene.staticMeshes) {
    if (set.mesh.indices.empty() || set.worldFromModel.empty()) continue;  // as SceneGpu skips them
    Aabb local;
    for (const StaticVertex& v : set.mesh.vertices) local.extend(v.position);
    const auto draw = static_cast<float>(commands.size());
    firsts_.push_back(static_cast<GLuint>(bounds.size()));
    for (std::size_t i = 0; i < set.worldFromModel.size(); ++i) {
      const Aabb world = local.transformed(set.worldFromModel[i]);
      bounds.push_back({glm::vec4(world.min, draw), glm::vec4(world.max, static_cast<float>(i))});
    }
    commands.push_back({static_cast<GLuint>(set.mesh.indices.size()), 0u, 0u, 0, 0u});
  }
  instanceCount_ = static_cast<int>(bounds.size());
  for (int k = 0; k < layers_; ++k) reset_.insert(reset_.end(), commands.begin(), commands.end());
  instances_ = gl::createStorageBuffer(bounds);
  firstsBuffer_ = gl::createStorageBuffer(firsts_);
  commands_ = gl::createStorageBuffer(reset_, GL_DYNAMIC_STORAGE_BIT);
  visible_ = gl::createStorageBuffer(std::vector<GLuint>(static_cast<std::size_t>(instanceCount_) * static_cast<std::size_t>(layers_)));
  program_ = gl::testbedShaderLibrary().build({{GL_COMPUTE_SHADER, "cull_casters.comp"}}, fitter.glslDefines());
}

void CasterCulling::cull(GLuint lightBuffer) {
  if (reset_.empty()) return;
  glNamedBufferSubData(commands_.id(), 0, static_cast<GLsizeiptr>(reset_.size() * sizeof(Command)), reset_.data());
  glBindBufferBase(GL_UNIFORM_BUFFER, lightBinding_, lightBuffer);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kInstancesBinding, instances_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCommandsBinding, commands_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kVisibleBinding, visible_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kFirstsBinding, firstsBuffer_.id());
  glUseProgram(program_.id());
  glProgramUniform3i(program_.id(), kCountsLocation, instanceCount_, static_cast<GLint>(firsts_.size()), layers_);
  glDispatchCompute(static_cast<GLuint>((instanceCount_ + 63) / 64), static_cast<GLuint>(layers_), 1);
  // The shadow pass reads the commands as indirect parameters and the lists in its vertex stage.
  glMemoryBarrier(GL_COMMAND_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
}

GLintptr CasterCulling::commandOffset(int layer, int draw) const {
  return static_cast<GLintptr>((static_cast<std::size_t>(layer) * firsts_.size() + static_cast<std::size_t>(draw)) *
                               sizeof(Command));
}

GLint CasterCulling::visibleBase(int layer, int draw) const {
  return layer * instanceCount_ + static_cast<GLint>(firsts_[static_cast<std::size_t>(draw)]);
}

}  // namespace shadowfit
