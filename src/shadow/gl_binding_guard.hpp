// Saves the GL bindings LightFitter's dispatches change and puts them back when it goes out of
// scope, so that fit() leaves an engine's state as it found it (include/shadowfit/light_fitter.hpp
// lists what that is). The queries are glGet* of client-visible state: no GPU round trip.
#pragma once

#include <shadowfit/light_fit_settings.hpp>

#include <epoxy/gl.h>

#include <array>

namespace shadowfit {

class GlBindingGuard {
 public:
  explicit GlBindingGuard(const GpuBindings& bindings);
  ~GlBindingGuard();
  GlBindingGuard(const GlBindingGuard&) = delete;
  GlBindingGuard& operator=(const GlBindingGuard&) = delete;

 private:
  struct IndexedBuffer {
    GLenum target;
    GLuint index;
    GLint buffer, start, size;
  };
  struct TextureUnit {
    GLuint unit;
    GLint texture, sampler;
  };
  struct ImageUnit {
    GLuint unit;
    GLint texture, level, layer, access, format;
    GLboolean layered;
  };
  static IndexedBuffer saveBuffer(GLenum target, GLuint index);
  static TextureUnit saveTexture(GLuint unit);

  GLint program_ = 0, activeTexture_ = 0, genericUniform_ = 0, genericStorage_ = 0;
  std::array<IndexedBuffer, 3> buffers_{};
  std::array<TextureUnit, 2> textures_{};
  ImageUnit image_{};
};

}  // namespace shadowfit
