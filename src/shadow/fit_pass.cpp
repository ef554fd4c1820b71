#include "shadow/fit_pass.hpp"

#include "gl/shader_library.hpp"
#include "shadow/glsl_defines.hpp"

namespace shadowfit {

FitPass::FitPass(const LightFitSettings& settings) : settings_(settings) {
  if (analysesView(settings)) build();
}

void FitPass::build() {
  program_ = gl::ShaderLibrary().build({{GL_COMPUTE_SHADER, "shadowfit/fit.comp"}}, bindingDefines(settings_.bindings));
}

void FitPass::run(GLuint boundsBuffer, GLuint lightBuffer) {
  if (!program_) build();  // basic and cascades fit only given bounds (probe::fitBounds)
  const GpuBindings& b = settings_.bindings;
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b.boundsBlock, boundsBuffer);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b.lightBlock, lightBuffer);  // fit.comp writes it
  const GLuint p = program_.id();
  glUseProgram(p);
  const CropSettings c = cropSettings(settings_);
  glProgramUniform4f(p, SHADOWFIT_LOC_CROP_SETTINGS, static_cast<float>(c.resolution), c.paddingTexels,
                     c.tightDepth ? 1.0f : 0.0f, c.minExtent);
  glProgramUniform1i(p, SHADOWFIT_LOC_PARTITION_LAYOUT, static_cast<GLint>(resolvedLayout(settings_)));
  glProgramUniform1i(p, SHADOWFIT_LOC_STABILIZE, settings_.stabilize == Stabilize::Snap ? 1 : 0);
  glDispatchCompute(1, 1, 1);  // one group of SHADOWFIT_MAX_LAYERS invocations, one per layer
  // The shadow pass's vertex shader and the lookups read the crop from the light buffer.
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_UNIFORM_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
}

}  // namespace shadowfit
