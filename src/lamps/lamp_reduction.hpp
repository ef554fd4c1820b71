// fit-atlas's one reduction on the GPU (shaders/shadowfit/lamp_reduce.comp): one dispatch over the camera
// depth gives, for every lamp and cube face, the box, the count and the demand histogram that
// lamp_allocation.hpp turns into slots on the GPU. Nothing is read back on the frame's path;
// read() is for the tests and the metrics, after the frame.
#pragma once

#include "gl/gl_handles.hpp"
#include "gl/shader_library.hpp"
#include "lamps/lamp_fit_atlas.hpp"

#include <span>
#include <vector>

namespace shadowfit {

class LampReduction {
 public:
  // Needs a current context; `shaders` holds lamp_reduce.comp (the testbed's library).
  // `keepShadowed` (fit-atlas +shadowed): a pixel counts only where the coarse S' atlas, bound
  // by LampCoarseAtlas::bindForReduction, does not find it clearly lit.
  LampReduction(const gl::ShaderLibrary& shaders, const GpuBindings& bindings, std::size_t lampCount, bool keepShadowed = false);
  // Over `depth` (DEPTH_COMPONENT32F, width x height, the camera's), with the lamp buffer bound
  // where shadowfit/lamps.glsl reads it and `faceViews` the lamps' whole face views (6 per lamp,
  // lampFaceView). Leaves the views and the figures bound where shadowfit/lamp_faces.glsl reads them.
  // `split`: one dispatch per lamp, each over every pixel for that lamp alone (the same figures;
  // what N single-light reductions cost).
  void run(GLuint depth, int width, int height, const glm::mat4& worldFromClip, const glm::vec3& wsEye,
           std::span<const glm::mat4> faceViews, bool split = false);
  // The last run's figures, 6 records per lamp (a read-back: a stall).
  std::vector<LampFaceDemand> read() const;

 private:
  GpuBindings bindings_;
  gl::Program program_;
  gl::Buffer views_, bounds_, emptyBounds_;
  std::size_t lamps_ = 0;
};

}  // namespace shadowfit
