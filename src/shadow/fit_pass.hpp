// The fit pass (thesis §3.1, §3.4 on the GPU; shaders/shadowfit/fit.comp): one invocation per
// layer turns the reduction's boxes into the layer's crop T in the light buffer, with the padding,
// tight depth, the partition layout and the snapping of Stabilize.
#pragma once

#include "gl/gl_handles.hpp"

#include <shadowfit/light_fit_settings.hpp>

namespace shadowfit {

class FitPass {
 public:
  explicit FitPass(const LightFitSettings& settings);
  // Bounds buffer -> crops in the light buffer; the barriers for the shadow pass and the lookups.
  void run(GLuint boundsBuffer, GLuint lightBuffer);

 private:
  void build();

  const LightFitSettings& settings_;
  gl::Program program_;
};

}  // namespace shadowfit
