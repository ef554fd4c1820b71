#include "shadow/depth_samplers.hpp"

namespace shadowfit {

gl::Sampler makeDepthSampler(DepthSampling sampling) {
  gl::Sampler sampler = gl::createSampler();
  const GLuint s = sampler.id();
  const GLint filter = sampling == DepthSampling::LookupLinear ? GL_LINEAR : GL_NEAREST;
  const GLint wrap = sampling == DepthSampling::RawNearest ? GL_CLAMP_TO_EDGE : GL_CLAMP_TO_BORDER;
  const bool compare = sampling == DepthSampling::LookupCompare || sampling == DepthSampling::LookupLinear;
  glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, filter);
  glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, filter);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_S, wrap);
  glSamplerParameteri(s, GL_TEXTURE_WRAP_T, wrap);
  const float farBorder[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  glSamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, farBorder);
  glSamplerParameteri(s, GL_TEXTURE_COMPARE_MODE, compare ? GL_COMPARE_REF_TO_TEXTURE : GL_NONE);
  glSamplerParameteri(s, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  return sampler;
}

}  // namespace shadowfit
