// What the metrics passes (metrics_pass, lamp_metrics_pass) share: their render targets and
// framebuffer, the start of their draw, and reading a target back as top-down rows (like Image)
// from GL's bottom-up ones. Testbed only: a read stalls the GPU.
#pragma once

#include "gl/depth_framebuffer.hpp"
#include "gl/gl_handles.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <initializer_list>
#include <vector>

namespace shadowfit {

inline gl::Texture makeMetricsTarget(GLenum format, int width, int height) {
  gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.id(), 1, format, width, height);
  return texture;
}

// A framebuffer drawing into `colors` (colour attachments 0, 1, ... in order) over `depth`,
// checked complete as the WHAT framebuffer.
inline gl::Framebuffer makeMetricsFramebuffer(std::initializer_list<GLuint> colors, GLuint depth, const char* what) {
  gl::Framebuffer framebuffer = gl::createFramebuffer();
  std::vector<GLenum> buffers;
  for (const GLuint color : colors) {
    buffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(buffers.size()));
    glNamedFramebufferTexture(framebuffer.id(), buffers.back(), color, 0);
  }
  glNamedFramebufferTexture(framebuffer.id(), GL_DEPTH_ATTACHMENT, depth, 0);
  glNamedFramebufferDrawBuffers(framebuffer.id(), static_cast<GLsizei>(buffers.size()), buffers.data());
  gl::requireCompleteFramebuffer(framebuffer.id(), what);
  return framebuffer;
}

// Binds `framebuffer` over the whole width x height image with its depth cleared and the scene
// draw's depth test (the caller clears the colour targets: their types differ).
inline void beginMetricsDraw(GLuint framebuffer, int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  const float clearDepth = 1.0f;
  glClearNamedFramebufferfv(framebuffer, GL_DEPTH, 0, &clearDepth);
}

// A 4-channel target of T (GL_RGBA + GL_FLOAT, GL_RGBA_INTEGER + GL_UNSIGNED_INT), top-down.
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

}  // namespace shadowfit
