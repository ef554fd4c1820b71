// The evsm filter's prefiltered map (shaders/shadowfit/evsm.glsl): an RGBA32F GL_TEXTURE_2D_ARRAY
// of the set's size holding each texel's four exponential moments, blurred per layer
// (shaders/shadowfit/evsm_moments.comp, two passes through a second array), remade from the set's
// depth once per frame before the first lookup, and bound on GpuBindings::momentsUnit with a
// bilinear sampler.
#pragma once

#include "gl/gl_handles.hpp"

#include <shadowfit/light_fit_settings.hpp>

namespace shadowfit {

class EvsmMoments {
 public:
  explicit EvsmMoments(const LightFitSettings& settings);
  // The moments of `depthArray` (the set), every layer. Leaves the program and the control image
  // unit as it found them; the moments unit then holds the blur's input, until bind().
  void update(GLuint depthArray) const;
  // The moments on the moments unit, for the lookup.
  void bind() const;

 private:
  const GpuBindings& bindings_;
  int resolution_, layers_;
  gl::Texture moments_, alongX_;
  gl::Program fromDepth_, alongY_;
  gl::Sampler nearest_, linear_;
};

}  // namespace shadowfit
