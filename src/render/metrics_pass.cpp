#include "render/metrics_pass.hpp"
#include "render/testbed_shaders.hpp"

#include "gl/shader_library.hpp"

#include <algorithm>

namespace shadowfit {
namespace {

gl::Texture makeTarget(GLenum format, int width, int height) {
  gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.id(), 1, format, width, height);
  return texture;
}

// Reads an RGBA32F target and flips it to top-down rows, keeping Vec's leading channels.
template <typename Vec>
std::vector<Vec> readTopDown(GLuint texture, int width, int height) {
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<glm::vec4> bottomUp(count);
  glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(count * sizeof(glm::vec4)), bottomUp.data());
  std::vector<Vec> out(count);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::vec4& v = bottomUp[static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
      out[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] = Vec(v);
    }
  return out;
}

}  // namespace

MetricsPass::MetricsPass(const Renderer& renderer) : renderer_(renderer) {
  const gl::ShaderLibrary shaders = gl::testbedShaderLibrary();
  const std::string defines = renderer.fitter().glslDefines() + "#define LIGHT_CLIP_VARYING 1\n";
  static_ = shaders.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "metrics.frag"}}, defines);
  skinned_ = shaders.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "metrics.frag"}},
                           defines + "#define SKINNED 1\n");
  const int w = renderer.settings().width, h = renderer.settings().height;
  position_ = makeTarget(GL_RGBA32F, w, h);
  normal_ = makeTarget(GL_RGBA32F, w, h);
  shadow_ = makeTarget(GL_RGBA32F, w, h);
  depth_ = makeTarget(GL_DEPTH_COMPONENT32F, w, h);
  framebuffer_ = gl::createFramebuffer();
  const GLuint fb = framebuffer_.id();
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT0, position_.id(), 0);
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT1, normal_.id(), 0);
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT2, shadow_.id(), 0);
  glNamedFramebufferTexture(fb, GL_DEPTH_ATTACHMENT, depth_.id(), 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glNamedFramebufferDrawBuffers(fb, 3, buffers);
  if (glCheckNamedFramebufferStatus(fb, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw std::runtime_error("metrics framebuffer incomplete");
}

PixelSamples MetricsPass::run() {
  const int w = renderer_.settings().width, h = renderer_.settings().height;
  const GLuint fb = framebuffer_.id();
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  for (GLint i = 0; i < 3; ++i) glClearNamedFramebufferfv(fb, GL_COLOR, i, zero);
  const float clearDepth = 1.0f;
  glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &clearDepth);
  renderer_.bindShadowLookup();
  renderer_.drawScene(static_.id(), skinned_.id(), renderer_.camera().clipFromWorld);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  PixelSamples samples;
  samples.width = w;
  samples.height = h;
  samples.position = readTopDown<glm::vec4>(position_.id(), w, h);
  samples.normal = readTopDown<glm::vec4>(normal_.id(), w, h);
  samples.shadow = readTopDown<glm::vec4>(shadow_.id(), w, h);
  return samples;
}

}  // namespace shadowfit
