#include "shadow/gl_binding_guard.hpp"

namespace shadowfit {

GlBindingGuard::IndexedBuffer GlBindingGuard::saveBuffer(GLenum target, GLuint index) {
  const bool uniform = target == GL_UNIFORM_BUFFER;
  IndexedBuffer b{target, index, 0, 0, 0};
  glGetIntegeri_v(uniform ? GL_UNIFORM_BUFFER_BINDING : GL_SHADER_STORAGE_BUFFER_BINDING, index, &b.buffer);
  glGetIntegeri_v(uniform ? GL_UNIFORM_BUFFER_START : GL_SHADER_STORAGE_BUFFER_START, index, &b.start);
  glGetIntegeri_v(uniform ? GL_UNIFORM_BUFFER_SIZE : GL_SHADER_STORAGE_BUFFER_SIZE, index, &b.size);
  return b;
}

GlBindingGuard::TextureUnit GlBindingGuard::saveTexture(GLuint unit) {
  TextureUnit t{unit, 0, 0};
  glActiveTexture(GL_TEXTURE0 + unit);
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &t.texture);
  glGetIntegerv(GL_SAMPLER_BINDING, &t.sampler);
  return t;
}

GlBindingGuard::GlBindingGuard(const GpuBindings& bindings) {
  glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
  glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
  glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &genericUniform_);
  glGetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &genericStorage_);
  buffers_ = {saveBuffer(GL_UNIFORM_BUFFER, bindings.lightBlock), saveBuffer(GL_SHADER_STORAGE_BUFFER, bindings.lightBlock),
              saveBuffer(GL_SHADER_STORAGE_BUFFER, bindings.boundsBlock)};
  textures_ = {saveTexture(bindings.inputUnit), saveTexture(bindings.coarseDepthUnit)};
  glActiveTexture(static_cast<GLenum>(activeTexture_));
  image_.unit = bindings.controlImageUnit;
  glGetIntegeri_v(GL_IMAGE_BINDING_NAME, image_.unit, &image_.texture);
  glGetIntegeri_v(GL_IMAGE_BINDING_LEVEL, image_.unit, &image_.level);
  glGetBooleani_v(GL_IMAGE_BINDING_LAYERED, image_.unit, &image_.layered);
  glGetIntegeri_v(GL_IMAGE_BINDING_LAYER, image_.unit, &image_.layer);
  glGetIntegeri_v(GL_IMAGE_BINDING_ACCESS, image_.unit, &image_.access);
  glGetIntegeri_v(GL_IMAGE_BINDING_FORMAT, image_.unit, &image_.format);
}

GlBindingGuard::~GlBindingGuard() {
  glUseProgram(static_cast<GLuint>(program_));
  for (const IndexedBuffer& b : buffers_) {
    // A size of 0 means the whole buffer was bound (glBindBufferBase), or nothing was.
    if (b.size > 0)
      glBindBufferRange(b.target, b.index, static_cast<GLuint>(b.buffer), b.start, b.size);
    else
      glBindBufferBase(b.target, b.index, static_cast<GLuint>(b.buffer));
  }
  // Indexed binds also set the generic binding point: put those back last.
  glBindBuffer(GL_UNIFORM_BUFFER, static_cast<GLuint>(genericUniform_));
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(genericStorage_));
  for (const TextureUnit& t : textures_) {
    // Not glBindTextureUnit(unit, 0): that would also unbind the unit's other targets.
    glActiveTexture(GL_TEXTURE0 + t.unit);
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(t.texture));
    glBindSampler(t.unit, static_cast<GLuint>(t.sampler));
  }
  glActiveTexture(static_cast<GLenum>(activeTexture_));
  glBindImageTexture(image_.unit, static_cast<GLuint>(image_.texture), image_.level, image_.layered, image_.layer,
                     static_cast<GLenum>(image_.access), static_cast<GLenum>(image_.format));
}

}  // namespace shadowfit
