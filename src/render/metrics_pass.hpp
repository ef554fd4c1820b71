// The metrics pass (testbed only): re-draws the renderer's current frame from the camera with
// shaders/metrics.frag and reads back, per pixel, what the ground-truth comparison needs.
#pragma once

#include "gl/gl_handles.hpp"
#include "reference/pixel_samples.hpp"
#include "render/renderer.hpp"

namespace shadowfit {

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
