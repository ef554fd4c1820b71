// The fitted shadow-map set the fitter owns: a DEPTH_COMPONENT32F GL_TEXTURE_2D_ARRAY of
// layerCount() layers of shadowResolution^2, a framebuffer and a caster pass per layer, and the
// lookup's samplers, bound by bindLookup() with the light buffer and S'; for the evsm filter its
// moments too, remade from the layers at the first bindLookup() after passes().
#pragma once

#include "gl/gl_handles.hpp"
#include "shadow/evsm_moments.hpp"

#include <shadowfit/light_fitter.hpp>

#include <memory>
#include <span>
#include <vector>

namespace shadowfit {

// Clears caster passes' depth targets to the far depth, whatever the engine left on: a clear obeys
// the depth mask, the scissor test and rasterizer discard, so those are set for it and put back.
void clearCasterDepth(std::span<const GLuint> framebuffers);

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
  std::vector<GLuint> framebufferIds_;  // the same, for clearCasterDepth
  std::vector<CasterPass> passes_;
  gl::Sampler compare_, raw_, linear_;
  std::unique_ptr<EvsmMoments> moments_;  // the evsm filter's
  mutable bool momentsReady_ = false;     // since the layers were last cleared
};

}  // namespace shadowfit
