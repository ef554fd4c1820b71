// The lamp metrics pass (testbed only): re-draws the renderer's current frame from the camera with
// shaders/lamp_metrics.frag and reads back, per pixel, which lamps it receives and which of them its
// shadow test calls lit.
#pragma once

#include "gl/gl_handles.hpp"
#include "reference/lamp_samples.hpp"
#include "render/renderer.hpp"

namespace shadowfit {

class LampMetricsPass {
 public:
  // Sized like the renderer's image; the renderer must have lamps. Needs a current OpenGL 4.5 context.
  explicit LampMetricsPass(const Renderer& renderer);
  // Call after renderer.render(t). Reads back from the GPU: testbed use only.
  LampSamples run();

 private:
  const Renderer& renderer_;
  MeshPrograms programs_;
  gl::Texture position_, normal_, lamps_, depth_;
  gl::Framebuffer framebuffer_;
};

}  // namespace shadowfit
