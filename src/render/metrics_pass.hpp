// The metrics pass (testbed only): re-draws the renderer's current frame from the camera with
// shaders/metrics.frag and reads back, per pixel, what the ground-truth comparison needs.
#pragma once

#include "gl/gl_handles.hpp"
#include "render/renderer.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace shadowfit {

// Rows top to bottom, like Image. See shaders/metrics.frag for the channels.
struct PixelSamples {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> position;  // xyz world, w = 1 on geometry
  std::vector<glm::vec4> normal;    // xyz camera-facing normal, w = 1 for a receiver
  std::vector<glm::vec4> shadow;    // x point-sampled visibility, y texels per pixel, z 1 if served, w the layer (-1 none)

  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); }
  bool isGeometry(std::size_t i) const { return position[i].w > 0.5f; }
  bool isReceiver(std::size_t i) const { return normal[i].w > 0.5f; }
  bool isServed(std::size_t i) const { return shadow[i].z > 0.5f; }
  int layer(std::size_t i) const { return static_cast<int>(shadow[i].w); }
};

class MetricsPass {
 public:
  // Sized like the renderer's image. Needs a current OpenGL 4.5 context.
  explicit MetricsPass(const Renderer& renderer);

  // Call after renderer.render(t). Reads back from the GPU: testbed use only, never a frame loop.
  PixelSamples run();

 private:
  const Renderer& renderer_;
  gl::Program static_, skinned_;
  gl::Texture position_, normal_, shadow_, depth_;
  gl::Framebuffer framebuffer_;
};

}  // namespace shadowfit
