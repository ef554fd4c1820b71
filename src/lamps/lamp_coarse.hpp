// fit-atlas +shadowed's S' (thesis §3.2, for every lamp at once): a coarse atlas holding every
// face of every lamp whole, kLampCoarseFaceSide texels a side, in a fixed grid (record 6 k + f at
// cell 6 k + f), drawn before the one reduction so that its keep test can leave out the pixels S'
// finds clearly lit (shaders/shadowfit/lamp_reduce.comp, KEEP_SHADOWED). Its layout is fixed, so the CPU
// writes its records; the casters draw into it as into the map (shadowfit/lamp_caster.glsl).
#pragma once

#include "gl/gl_handles.hpp"
#include "lamps/lamp_layout.hpp"

#include <shadowfit/light_fit_settings.hpp>

#include <functional>
#include <span>
#include <utility>
#include <vector>

namespace shadowfit {

inline constexpr int kLampCoarseFaceSide = 128;
// The coarse atlas's side for `lampCount` lamps: a square grid of 6 cells per lamp.
int lampCoarseSide(std::size_t lampCount);

class LampCoarseAtlas {
 public:
  // Needs a current context; room for the faces of `lampCount` lamps.
  LampCoarseAtlas(const GpuBindings& bindings, std::size_t lampCount);
  // This frame's views (the lamps' reach may change with the scene's bounds).
  void update(std::span<const Light> lamps, std::span<const float> reach);
  // Draws the casters of `faces` ((lamp, record) pairs) into their cells, with the records bound
  // where the casters read them (the slots' binding) and the state LampShadows::render sets.
  using DrawCasters = std::function<void(int lamp, int record)>;
  void render(std::span<const std::pair<int, int>> faces, const DrawCasters& drawStatic, const DrawCasters& drawMoving) const;
  // The records at the coarse slots' binding and the map on the lamps' map unit with
  // `compareSampler`, where the reduction's keep test reads them.
  void bindForReduction(GLuint compareSampler) const;
  int side() const { return side_; }
  GLuint depthTexture() const { return depth_.id(); }

 private:
  GpuBindings bindings_;
  int columns_ = 1, side_ = kLampCoarseFaceSide;
  gl::Texture depth_;
  gl::Framebuffer framebuffer_;
  gl::Buffer records_;
};

}  // namespace shadowfit
