// LightFitter::recentLayers(): copies of the light buffer (gl::FencedReadback), read once the GPU
// has finished them: a display learns the crops a frame or two late without ever waiting.
#pragma once

#include "gl/fenced_readback.hpp"

#include <shadowfit/light_fitter.hpp>

#include <optional>
#include <vector>

namespace shadowfit {

class LayerReadback {
 public:
  LayerReadback();

  // Takes every finished copy (newest last), queues a copy of `lightBuffer`, returns the newest.
  std::optional<std::vector<LightLayer>> next(GLuint lightBuffer);

 private:
  gl::FencedReadback copies_;
  std::optional<std::vector<LightLayer>> latest_;
};

}  // namespace shadowfit
