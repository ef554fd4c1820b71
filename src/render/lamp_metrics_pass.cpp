#include "render/lamp_metrics_pass.hpp"

#include "gl/gl_debug.hpp"

#include <stdexcept>

namespace shadowfit {
namespace {

gl::Texture makeTarget(GLenum format, int width, int height) {
  gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.id(), 1, format, width, height);
  return texture;
}

// Reads a 4-channel target (T float or unsigned) bottom-up, returns top-down rows.
template <typename T>
std::vector<glm::vec<4, T>> readTopDown(GLuint texture, GLenum format, GLenum type, int width, int height) {
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<glm::vec<4, T>> bottomUp(count), out(count);
  glGetTextureImage(texture, 0, format, type, static_cast<GLsizei>(count * sizeof(glm::vec<4, T>)), bottomUp.data());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      out[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)] =
          bottomUp[static_cast<std::size_t>(height - 1 - y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)];
  return out;
}

}  // namespace

LampMetricsPass::LampMetricsPass(const Renderer& renderer) : renderer_(renderer) {
  if (!renderer.lampShadows()) throw std::invalid_argument("the lamp metrics pass needs a scene with lamps");
  programs_ = renderer.buildMeshPrograms("lamp_metrics.frag", "");
  const int w = renderer.settings().width, h = renderer.settings().height;
  position_ = makeTarget(GL_RGBA32F, w, h);
  normal_ = makeTarget(GL_RGBA32F, w, h);
  lamps_ = makeTarget(GL_RGBA32UI, w, h);
  depth_ = makeTarget(GL_DEPTH_COMPONENT32F, w, h);
  framebuffer_ = gl::createFramebuffer();
  const GLuint fb = framebuffer_.id();
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT0, position_.id(), 0);
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT1, normal_.id(), 0);
  glNamedFramebufferTexture(fb, GL_COLOR_ATTACHMENT2, lamps_.id(), 0);
  glNamedFramebufferTexture(fb, GL_DEPTH_ATTACHMENT, depth_.id(), 0);
  const GLenum buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glNamedFramebufferDrawBuffers(fb, 3, buffers);
  gl::requireCompleteFramebuffer(fb, "lamp metrics");
}

LampSamples LampMetricsPass::run() {
  const int w = renderer_.settings().width, h = renderer_.settings().height;
  const GLuint fb = framebuffer_.id();
  glBindFramebuffer(GL_FRAMEBUFFER, fb);
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const GLuint none[4] = {0, 0, 0, 0};
  glClearNamedFramebufferfv(fb, GL_COLOR, 0, zero);
  glClearNamedFramebufferfv(fb, GL_COLOR, 1, zero);
  glClearNamedFramebufferuiv(fb, GL_COLOR, 2, none);
  const float clearDepth = 1.0f;
  glClearNamedFramebufferfv(fb, GL_DEPTH, 0, &clearDepth);
  renderer_.bindShadowLookup();
  renderer_.drawScene(programs_, renderer_.camera().clipFromWorld);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);

  LampSamples s;
  s.width = w;
  s.height = h;
  s.clipFromWorld = renderer_.camera().clipFromWorld;
  s.position = readTopDown<float>(position_.id(), GL_RGBA, GL_FLOAT, w, h);
  s.normal = readTopDown<float>(normal_.id(), GL_RGBA, GL_FLOAT, w, h);
  const std::vector<glm::uvec4> bits = readTopDown<glm::uint>(lamps_.id(), GL_RGBA_INTEGER, GL_UNSIGNED_INT, w, h);
  s.receives.resize(bits.size());
  s.lit.resize(bits.size());
  for (std::size_t i = 0; i < bits.size(); ++i) {
    s.receives[i] = std::uint64_t{bits[i].x} | std::uint64_t{bits[i].y} << 32;
    s.lit[i] = std::uint64_t{bits[i].z} | std::uint64_t{bits[i].w} << 32;
  }
  return s;
}

}  // namespace shadowfit
