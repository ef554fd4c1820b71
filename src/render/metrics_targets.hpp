// What the metrics passes (metrics_pass, lamp_metrics_pass) share: their render targets, and
// reading one back as top-down rows (like Image) from GL's bottom-up ones. Testbed only: a read
// stalls the GPU.
#pragma once

#include "gl/gl_handles.hpp"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace shadowfit {

inline gl::Texture makeMetricsTarget(GLenum format, int width, int height) {
  gl::Texture texture = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(texture.id(), 1, format, width, height);
  return texture;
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
