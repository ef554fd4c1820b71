#include "shadow/shadow_map_set.hpp"

#include "gl/depth_framebuffer.hpp"
#include "shadow/depth_samplers.hpp"

#include <stdexcept>
#include <string>

namespace shadowfit {

// Everything the pass's depths depend on is set here, whatever the engine left on: its scissor
// would clip the map, its culling drop the casters' other sides (casters cast from both), its
// polygon offset move every depth (the lookup's bias is the library's), its depth range squeeze
// them. The engine's colour mask cannot matter: the targets are depth-only.
void CasterPass::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(viewport.x, viewport.y, viewport.z, viewport.w);
  glBindBufferBase(GL_UNIFORM_BUFFER, lightBinding, lightBuffer);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDepthRangef(0.0f, 1.0f);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glDisable(GL_RASTERIZER_DISCARD);
  if (depthClamp) glEnable(GL_DEPTH_CLAMP);
  else glDisable(GL_DEPTH_CLAMP);
}

void clearCasterDepth(std::span<const GLuint> framebuffers) {
  GLboolean depthMask = GL_TRUE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
  const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST), discard = glIsEnabled(GL_RASTERIZER_DISCARD);
  glDepthMask(GL_TRUE);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_RASTERIZER_DISCARD);
  const float far = 1.0f;
  for (GLuint f : framebuffers) glClearNamedFramebufferfv(f, GL_DEPTH, 0, &far);
  glDepthMask(depthMask);
  if (scissor) glEnable(GL_SCISSOR_TEST);
  if (discard) glEnable(GL_RASTERIZER_DISCARD);
}

ShadowMapSet::ShadowMapSet(const LightFitSettings& settings, GLuint lightBuffer) : settings_(settings) {
  const int layers = settings.layerCount(), res = settings.shadowResolution;
  texture_ = gl::createTexture(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(texture_.id(), 1, GL_DEPTH_COMPONENT32F, res, res, layers);
  for (int k = 0; k < layers; ++k) {
    const std::string what = "LightFitter: shadow-map layer " + std::to_string(k);
    gl::Framebuffer framebuffer = gl::createDepthFramebuffer(texture_.id(), k, what.c_str());
    CasterPass p;
    p.framebuffer = framebuffer.id();
    p.viewport = glm::ivec4(0, 0, res, res);
    p.layer = k;
    p.lightBuffer = lightBuffer;
    p.lightBinding = settings.bindings.lightBlock;
    // Casters in front of a tightened near plane are pancaked onto it, not clipped (thesis §3.4).
    // A warped map (lispsm, the fit inside the warp) holds the focus body's depths only: casters
    // toward the light clamp to 0.
    p.depthClamp = settings.depthRange == DepthRange::Tight || warpsMap(settings);
    passes_.push_back(p);
    framebufferIds_.push_back(framebuffer.id());
    framebuffers_.push_back(std::move(framebuffer));
  }
  compare_ = makeDepthSampler(DepthSampling::LookupCompare);
  raw_ = makeDepthSampler(DepthSampling::LookupRaw);
  linear_ = makeDepthSampler(DepthSampling::LookupLinear);
  if (settings.filter.kind == ShadowFilter::Kind::Evsm) moments_ = std::make_unique<EvsmMoments>(settings);
}

std::span<const CasterPass> ShadowMapSet::passes() {
  clearCasterDepth(framebufferIds_);  // every layer in one save and restore of the engine's state
  momentsReady_ = false;  // the layers are about to be redrawn
  return passes_;
}

void ShadowMapSet::bindLookup(GLuint lightBuffer, GLuint coarseMap) const {
  const GpuBindings& b = settings_.bindings;
  glBindBufferBase(GL_UNIFORM_BUFFER, b.lightBlock, lightBuffer);
  glBindTextureUnit(b.shadowMapUnit, texture_.id());
  glBindSampler(b.shadowMapUnit, compare_.id());
  glBindTextureUnit(b.shadowDepthUnit, texture_.id());
  glBindSampler(b.shadowDepthUnit, raw_.id());
  glBindTextureUnit(b.shadowLinearUnit, texture_.id());
  glBindSampler(b.shadowLinearUnit, linear_.id());
  // Bound in every mode (an unused sampler still needs a complete texture): S', or the set. The
  // S' fallback is a sampler2DShadow: the compare sampler serves it.
  glBindTextureUnit(b.coarseMapUnit, coarseMap ? coarseMap : texture_.id());
  glBindSampler(b.coarseMapUnit, compare_.id());
  if (!moments_) return;
  if (!momentsReady_) moments_->update(texture_.id());
  momentsReady_ = true;
  moments_->bind();
}

}  // namespace shadowfit
