#include "shadow/shadow_map_set.hpp"

#include "shadow/depth_samplers.hpp"

#include <stdexcept>
#include <string>

namespace shadowfit {

void CasterPass::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(viewport.x, viewport.y, viewport.z, viewport.w);
  glBindBufferBase(GL_UNIFORM_BUFFER, lightBinding, lightBuffer);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  if (depthClamp) glEnable(GL_DEPTH_CLAMP);
  else glDisable(GL_DEPTH_CLAMP);
}

ShadowMapSet::ShadowMapSet(const LightFitSettings& settings, GLuint lightBuffer) : settings_(settings) {
  const int layers = settings.layerCount(), res = settings.shadowResolution;
  texture_ = gl::createTexture(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(texture_.id(), 1, GL_DEPTH_COMPONENT32F, res, res, layers);
  for (int k = 0; k < layers; ++k) {
    gl::Framebuffer framebuffer = gl::createFramebuffer();
    glNamedFramebufferTextureLayer(framebuffer.id(), GL_DEPTH_ATTACHMENT, texture_.id(), 0, k);
    glNamedFramebufferDrawBuffer(framebuffer.id(), GL_NONE);
    glNamedFramebufferReadBuffer(framebuffer.id(), GL_NONE);
    if (glCheckNamedFramebufferStatus(framebuffer.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("LightFitter: the shadow map's layer " + std::to_string(k) + " is not a complete framebuffer");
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
    framebuffers_.push_back(std::move(framebuffer));
  }
  compare_ = makeDepthSampler(DepthSampling::LookupCompare);
  raw_ = makeDepthSampler(DepthSampling::LookupRaw);
  linear_ = makeDepthSampler(DepthSampling::LookupLinear);
  if (settings.filter.kind == ShadowFilter::Kind::Evsm) moments_ = std::make_unique<EvsmMoments>(settings);
}

std::span<const CasterPass> ShadowMapSet::passes() {
  const float clearDepth = 1.0f;
  for (const gl::Framebuffer& f : framebuffers_) glClearNamedFramebufferfv(f.id(), GL_DEPTH, 0, &clearDepth);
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
