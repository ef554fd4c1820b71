// Fit-counted's counting buffer (thesis §3.2's caster-receiver pairs without S'): every visible
// pixel's light depth scattered into a light-space grid (nearest and farthest per cell), then the
// grid's pair cells spread over blocks and a square of casterSpreadCells() cells, into the
// one-fetch map the keep test reads (keep_pixel.glsl, SHADOWFIT_KEEP_MIN_MAP).
#pragma once

#include "gl/gl_handles.hpp"
#include "shadow/view_reduction.hpp"

#include <shadowfit/light_fitter.hpp>

namespace shadowfit {

// How many grid cells a pair cell's nearest depth reaches (grid side / 32).
int casterSpreadCells(const LightFitSettings& settings);
// The side of the keep map: one texel per block of 4 x 4 grid cells.
int spreadBlocks(const LightFitSettings& settings);

class CasterGrid {
 public:
  // fit-counted only; `rawNearest` is the fitter's raw depth sampler (depth_samplers.hpp).
  CasterGrid(const LightFitSettings& settings, GLuint rawNearest);

  // Scatters the camera depth `input` into the grid (the light block bound as the scene fit's),
  // then spreads it into the keep map and binds that on the coarse-depth unit.
  void build(GLuint input, int width, int height, const ViewTransforms& view, GLuint lightBuffer);
  GLuint grid() const { return grid_.id(); }

 private:
  const LightFitSettings& settings_;
  gl::Texture grid_, keepMap_;
  gl::Texture scratch_[3];  // the pair cells, their block minima, spread along x
  gl::Program scatter_, pairCells_, blocks_, rows_, columns_;
  GLuint rawNearest_;
};

}  // namespace shadowfit
