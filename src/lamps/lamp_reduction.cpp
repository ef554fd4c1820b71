#include "lamps/lamp_reduction.hpp"

#include "lamps/lamp_slot_gpu.hpp"
#include "shadow/glsl_defines.hpp"

#include <shadowfit/light_crop.hpp>

#include <glm/gtc/type_ptr.hpp>

namespace shadowfit {
LampReduction::LampReduction(const gl::ShaderLibrary& shaders, const GpuBindings& bindings, std::size_t lampCount, bool keepShadowed)
    : bindings_(bindings), lamps_(lampCount) {
  program_ = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/lamp_reduce.comp"}},
                           bindingDefines(bindings) + (keepShadowed ? "#define KEEP_SHADOWED 1\n" : ""));
  const std::size_t faces = std::max<std::size_t>(6 * lampCount, 1);
  views_ = gl::createStorageBuffer(static_cast<GLsizeiptr>(faces * sizeof(glm::mat4)), GL_DYNAMIC_STORAGE_BIT);
  bounds_ = gl::createStorageBuffer(static_cast<GLsizeiptr>(faces * sizeof(FaceBoundsGpu)), GL_DYNAMIC_STORAGE_BIT);
  // What every run starts from (copied on the GPU): empty boxes, no pixels.
  FaceBoundsGpu empty{};
  empty.minBits[0] = empty.minBits[1] = 0xFFFFFFFFu;
  emptyBounds_ = gl::createStorageBuffer(std::vector<FaceBoundsGpu>(faces, empty));
}

void LampReduction::run(GLuint depth, int width, int height, const glm::mat4& worldFromClip, const glm::vec3& wsEye,
                        std::span<const glm::mat4> faceViews, bool split) {
  const std::size_t faces = 6 * lamps_;
  if (faces == 0) return;
  glNamedBufferSubData(views_.id(), 0, static_cast<GLsizeiptr>(faces * sizeof(glm::mat4)), faceViews.data());
  glCopyNamedBufferSubData(emptyBounds_.id(), bounds_.id(), 0, 0, static_cast<GLsizeiptr>(faces * sizeof(FaceBoundsGpu)));
  glUseProgram(program_.id());
  glProgramUniformMatrix4fv(program_.id(), SHADOWFIT_LOC_LAMP_WORLD_FROM_CLIP, 1, GL_FALSE, glm::value_ptr(worldFromClip));
  glProgramUniform2i(program_.id(), SHADOWFIT_LOC_LAMP_IMAGE_SIZE, width, height);
  glProgramUniform3f(program_.id(), SHADOWFIT_LOC_LAMP_EYE, wsEye.x, wsEye.y, wsEye.z);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, bindings_.lampFaceViewsBlock, views_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, bindings_.lampFaceBoundsBlock, bounds_.id());
  glBindTextureUnit(bindings_.inputUnit, depth);
  glBindSampler(bindings_.inputUnit, 0);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  const GLuint groupsX = static_cast<GLuint>((width + 15) / 16), groupsY = static_cast<GLuint>((height + 15) / 16);
  for (int lamp = split ? 0 : -1; lamp < (split ? static_cast<int>(lamps_) : 0); ++lamp) {
    glProgramUniform1i(program_.id(), SHADOWFIT_LOC_LAMP_ONLY, lamp);
    glDispatchCompute(groupsX, groupsY, 1);
  }
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);  // lamp_allocate.comp reads the figures next
}

std::vector<LampFaceDemand> LampReduction::read() const {
  const std::size_t faces = 6 * lamps_;
  std::vector<LampFaceDemand> out(faces);
  if (faces == 0) return out;
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<FaceBoundsGpu> read(faces);
  glGetNamedBufferSubData(bounds_.id(), 0, static_cast<GLsizeiptr>(faces * sizeof(FaceBoundsGpu)), read.data());
  for (std::size_t i = 0; i < faces; ++i) {
    const FaceBoundsGpu& b = read[i];
    LampFaceDemand& d = out[i];
    d.count = static_cast<int>(b.count);
    d.demanded = static_cast<int>(b.demanded);
    for (int k = 0; k < kLampDemandBins; ++k) d.demand[static_cast<std::size_t>(k)] = static_cast<int>(b.demand[k]);
    if (d.count > 0) {
      d.lo = {floatFromOrderedBits(b.minBits[0]), floatFromOrderedBits(b.minBits[1])};
      d.hi = {floatFromOrderedBits(b.maxBits[0]), floatFromOrderedBits(b.maxBits[1])};
    }
  }
  return out;
}

}  // namespace shadowfit
