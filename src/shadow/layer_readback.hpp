// LightFitter::recentLayers(): a ring of copies of the light buffer, each with the fence of the
// frame that wrote it, read once the GPU has finished it: a display learns the crops a frame or
// two late without ever waiting.
#pragma once

#include "gl/gl_handles.hpp"

#include <shadowfit/light_fitter.hpp>

#include <array>
#include <optional>
#include <vector>

namespace shadowfit {

class LayerReadback {
 public:
  LayerReadback() = default;
  ~LayerReadback();
  LayerReadback(const LayerReadback&) = delete;
  LayerReadback& operator=(const LayerReadback&) = delete;

  // Takes every finished copy (newest last), queues a copy of `lightBuffer`, returns the newest.
  std::optional<std::vector<LightLayer>> next(GLuint lightBuffer);

 private:
  struct Copy {
    gl::Buffer buffer;
    GLsync fence = nullptr;
  };
  std::array<Copy, 3> copies_;
  std::size_t next_ = 0;
  std::optional<std::vector<LightLayer>> latest_;
};

}  // namespace shadowfit
