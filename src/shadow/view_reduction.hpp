// The reduction of the camera's view to the kept pixels' boxes in the scene fit's light space
// (thesis §4.2, Table 4-1): the compute dispatch (many pixels per invocation, or the thesis' one
// 1024-thread group), for depth partitions a view-depth range pre-pass first, or the CPU path that
// reads the control texels back. Its output is the bounds buffer (ShadowfitBounds) the fit pass
// reads.
#pragma once

#include "gl/gl_handles.hpp"

#include <shadowfit/light_fitter.hpp>

#include <cstdint>
#include <string>

namespace shadowfit {

// Mirrors ShadowfitBox and ShadowfitBounds in shaders/shadowfit/bounds_buffer.glsl: light x, y,
// z and view depth, as order-preserving bits.
struct BoxGpu {
  std::uint32_t minBits[4] = {0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu, 0xFFFFFFFFu};
  std::uint32_t maxBits[4] = {0u, 0u, 0u, 0u};
  std::uint32_t count = 0;
  std::uint32_t seen = 0;  // kept[0] only: the visible (geometry) pixels the reduction looked at
  std::uint32_t unused[2] = {0u, 0u};
};
struct BoundsGpu {
  BoxGpu kept[6];  // per cube face (sun and spot: kept[0])
  BoxGpu layers[kMaxLayers];
  BoxGpu tiles[kMaxLayers];
};

// Components [first, first + n) of a box as a LightBounds' x, y, z.
LightBounds boundsOf(const BoxGpu& box, int first = 0, int n = 3);

// What the reduction reconstructs camera pixels with: camera clip -> world -> scene-fit light.
struct ViewTransforms {
  glm::mat4 worldFromCameraClip{1.0f};
  glm::mat4 lightClipFromWorld{1.0f};
  glm::vec4 lightViewZRow{0.0f};
};
ViewTransforms viewTransforms(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld);
// Sets the transforms on a program with the SHADOWFIT_LOC_* reconstruction uniforms.
void setViewUniforms(GLuint program, const ViewTransforms& view);

class ViewReduction {
 public:
  // Compiles the reduction for the settings (nothing unless analysesView) with the keep test's
  // defines `keepDefines`; `rawNearest` is the fitter's raw depth sampler (depth_samplers.hpp).
  ViewReduction(const LightFitSettings& settings, const std::string& keepDefines, GLuint rawNearest);

  // Empties the bounds buffer, then reduces `input` (camera depth, or the control texture) of
  // width x height; the keep test's textures and the light block are bound by the caller.
  void run(GLuint input, int width, int height, const ViewTransforms& view);
  // Puts `bounds` into layer 0's box (an engine's own reduction, or tests).
  void setBounds(const LightBounds& bounds);
  GLuint boundsBuffer() const { return bounds_.id(); }
  BoundsGpu read() const;  // waits for the GPU

  // fit-shadowed from camera depth: keep every visible pixel the light reaches, S' not read (the
  // frames CoarseSkip skips S'), from the next run() on.
  void setKeepAll(bool keepAll) { keepAll_ = keepAll; }
  // The per-pixel control texels of the camera-depth reduction, kept from the next run() on.
  void setKeepControl(bool keep) { keepControl_ = keep; }
  GLuint controlCopy() const { return controlCopy_.id(); }

 private:
  void dispatch(GLuint program, int width, int height, const ViewTransforms& view) const;
  void reduceOnCpu(GLuint input, int width, int height);

  const LightFitSettings& settings_;
  gl::Buffer bounds_;
  gl::Program reduce_, reduceWriting_, reduceRange_;
  GLuint rawNearest_;
  gl::Texture controlCopy_;
  int controlWidth_ = 0, controlHeight_ = 0;
  bool keepControl_ = false;
  bool keepAll_ = false;
};

}  // namespace shadowfit
