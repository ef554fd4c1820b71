// Fit-shadowed's keep test (thesis §3.2): S', the scene fit drawn at a coarser resolution before
// the reduction (its target, light buffer and caster passes), and the one-fetch map of its 3 x 3
// minimum (KeepTest::MinMap) that prepare() computes once per frame after S' is drawn. bind()
// then puts what the keep test reads on the coarse-depth unit. Fit-counted's keep map comes from
// its counting grid instead (caster_grid.hpp).
#pragma once

#include "gl/gl_handles.hpp"
#include "shadow/light_block.hpp"

#include <shadowfit/light_fitter.hpp>

#include <span>
#include <vector>

namespace shadowfit {

// S''s side in texels: 1/divisor of the set's texels per side, the set of K layers taken as one
// map of the same memory (sqrt(K) RES); per face for a point light. S' decides which pixels a
// layer serves, and a coarser one leaves more shadowed pixels to no layer.
int coarseSide(const LightFitSettings& settings);
// S''s texture size: the side square, or 3 x 2 faces of it for a point light.
glm::ivec2 coarseSize(const LightFitSettings& settings);
// S' texel size over the fitted map's scene-fit texel size (the light buffer carries it).
float coarseTexelScale(const LightFitSettings& settings);

class CoarseKeepTest {
 public:
  // `rawNearest` is the fitter's raw depth sampler (depth_samplers.hpp).
  CoarseKeepTest(const LightFitSettings& settings, GLuint rawNearest);

  // S''s light block for this frame: the scene fit, uncropped, its texels coarseTexelScale() larger.
  void beginFrame(const LightTransform& sceneFit, const glm::mat4& cameraClipFromWorld);
  // S' cleared, and its passes (one, or a point light's six faces in the atlas); none unless fit-shadowed.
  std::span<const CasterPass> coarsePasses();
  // MinMap: S''s 3 x 3 minimum, once per frame (S' must be drawn by now).
  void prepare();
  // The light block at bindings.lightBlock (the caller's) and S' raw or its minimum on coarseDepthUnit.
  void bind(GLuint lightBuffer) const;

  GLuint coarseMap() const { return coarseMap_.id(); }

 private:
  const LightFitSettings& settings_;
  gl::Buffer coarseLight_;
  gl::Texture coarseMap_, coarseMin_;
  gl::Framebuffer framebuffer_;
  gl::Program minPass_;
  GLuint rawNearest_;
  std::vector<CasterPass> passes_;
  bool minReady_ = false;
};

// Runs one 8 x 8-invocation pass of coarse_min.comp over `size` into `output` (the input is
// what the coarse-depth unit holds), then the barrier its texture readers need.
void runMinPass(GLuint program, GLuint output, glm::ivec2 size, const GpuBindings& bindings, GLenum format = GL_R32F);

}  // namespace shadowfit
