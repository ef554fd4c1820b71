// The fitted shadow-map set the fitter owns: a DEPTH_COMPONENT32F GL_TEXTURE_2D_ARRAY of
// layerCount() layers of shadowResolution^2, a framebuffer and a caster pass per layer, and the
// lookup's samplers, bound by bindLookup() with the light buffer and S'.
#pragma once

#include "gl/gl_handles.hpp"

#include <shadowfit/light_fitter.hpp>

#include <span>
#include <vector>

namespace shadowfit {

class ShadowMapSet {
 public:
  ShadowMapSet(const LightFitSettings& settings, GLuint lightBuffer);

  // Every layer cleared to the far depth, and their passes.
  std::span<const CasterPass> passes();
  // shadowfit/lookup.glsl's bindings: the light block, the set on the three lookup units, and on
  // the S' fallback's unit `coarseMap` (or, where there is none, the set: a sampler the lookup
  // declares still needs a complete texture).
  void bindLookup(GLuint lightBuffer, GLuint coarseMap) const;
  GLuint texture() const { return texture_.id(); }

 private:
  const LightFitSettings& settings_;
  gl::Texture texture_;
  std::vector<gl::Framebuffer> framebuffers_;
  std::vector<CasterPass> passes_;
  gl::Sampler compare_, raw_, linear_;
};

}  // namespace shadowfit
