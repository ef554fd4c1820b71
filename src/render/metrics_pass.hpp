// The metrics pass (testbed only): re-draws the renderer's current frame from the camera with
// shaders/metrics.frag and reads back, per pixel, what the ground-truth comparison needs. It keeps
// a copy of each frame's light buffer and shadow-map set, so that the next run() can also ask the
// previous frame's shadow test about every surface point it shows (the temporal flips).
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
  // "Previous" is the frame of the last run() (none for the first, or after forgetPrevious());
  // with `temporal` false the previous frame is neither asked nor kept (overlays that need no
  // flips skip the second draw and the copies).
  PixelSamples run(bool temporal = true);
  void forgetPrevious() { hasPrevious_ = false; }

 private:
  void drawPreviousLookup();
  void keepThisFrame();

  const Renderer& renderer_;
  MeshPrograms current_, previous_;  // the first draw (metrics.frag), the previous frame's lookup
  gl::Texture position_, normal_, shadow_, previousPosition_, previousShadow_, depth_;
  gl::Framebuffer framebuffer_, previousFramebuffer_;
  // The last run()'s frame: its light buffer, its shadow-map set and S' (fit-shadowed).
  gl::Buffer keptLight_;
  gl::Texture keptShadowMap_, keptCoarseMap_;
  bool hasPrevious_ = false;
};

}  // namespace shadowfit
