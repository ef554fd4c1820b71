#include "shadow/evsm_moments.hpp"

#include "gl/shader_library.hpp"
#include "shadow/gl_binding_guard.hpp"
#include "shadow/glsl_defines.hpp"

namespace shadowfit {

EvsmMoments::EvsmMoments(const LightFitSettings& settings)
    : bindings_(settings.bindings), resolution_(settings.shadowResolution), layers_(settings.layerCount()) {
  for (gl::Texture* t : {&moments_, &alongX_}) {
    *t = gl::createTexture(GL_TEXTURE_2D_ARRAY);
    glTextureStorage3D(t->id(), 1, GL_RGBA32F, resolution_, resolution_, layers_);
  }
  const std::string defines = bindingDefines(bindings_);
  fromDepth_ = gl::ShaderLibrary().build({{GL_COMPUTE_SHADER, "shadowfit/evsm_moments.comp"}},
                                         defines + "#define SHADOWFIT_EVSM_FROM_DEPTH 1\n");
  alongY_ = gl::ShaderLibrary().build({{GL_COMPUTE_SHADER, "shadowfit/evsm_moments.comp"}}, defines);
  nearest_ = gl::createSampler();
  linear_ = gl::createSampler();
  for (GLuint s : {nearest_.id(), linear_.id()}) {
    const GLint filter = s == linear_.id() ? GL_LINEAR : GL_NEAREST;
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, filter);
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, filter);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
}

void EvsmMoments::update(GLuint depthArray) const {
  const GlBindingGuard guard(bindings_);
  const GLuint groups = static_cast<GLuint>((resolution_ + 7) / 8);
  auto pass = [&](GLuint program, GLuint source, GLuint target) {
    glBindTextureUnit(bindings_.momentsUnit, source);
    glBindSampler(bindings_.momentsUnit, nearest_.id());
    glBindImageTexture(bindings_.controlImageUnit, target, 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glUseProgram(program);
    glDispatchCompute(groups, groups, static_cast<GLuint>(layers_));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
  };
  pass(fromDepth_.id(), depthArray, alongX_.id());
  pass(alongY_.id(), alongX_.id(), moments_.id());
}

void EvsmMoments::bind() const {
  glBindTextureUnit(bindings_.momentsUnit, moments_.id());
  glBindSampler(bindings_.momentsUnit, linear_.id());
}

}  // namespace shadowfit
