// One smooth character's ACC patches on the GPU (src/subdiv/acc_patches.hpp): the bind-pose cage
// and the patches' stencils, uploaded once; per frame two compute dispatches skin the cage with
// the character's bone matrices (this frame's and the previous) and sum every patch control point
// from its stencil; the passes then draw the patches through the tessellation stages
// (shaders/smooth_patch.*), one GL patch of one vertex per cage quad.
#pragma once

#include "gl/gl_handles.hpp"
#include "scene/scene.hpp"

namespace shadowfit {

class SmoothPatchesGpu {
 public:
  // Throws std::invalid_argument when the cage is not one the patches serve (subdiv::analyseCage).
  explicit SmoothPatchesGpu(const Character& character);

  // Skins the cage and writes the patch points; the character's current and previous skin
  // matrices must be bound at storage bindings 1 and 11 (SceneGpu's).
  void update(GLuint skinProgram, GLuint pointsProgram) const;
  // Binds the patch buffers and draws every patch `copies` times (the layered shadow pass) with
  // `program` (current, built from the smooth_patch stages).
  void draw(GLuint program, int copies) const;
  int patchCount() const { return patchCount_; }

 private:
  gl::Buffer cage_, skinned_, previousSkinned_, stencilStarts_, stencilTerms_;
  gl::Buffer points_, previousPoints_, corners_;
  int cageVertices_ = 0, patchCount_ = 0, pointCount_ = 0;
};

}  // namespace shadowfit
