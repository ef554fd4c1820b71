// What a LightFitter holds, pass by pass (each in its own file under src/shadow/), and the one
// door the probes (light_fitter_probe.cpp) come in by.
#pragma once

#include "shadow/caster_grid.hpp"
#include "shadow/coarse_skip.hpp"
#include "shadow/depth_samplers.hpp"
#include "shadow/fit_pass.hpp"
#include "shadow/keep_test.hpp"
#include "shadow/layer_readback.hpp"
#include "shadow/shadow_map_set.hpp"
#include "shadow/view_reduction.hpp"

#include <shadowfit/light_fitter.hpp>

#include <memory>

namespace shadowfit {

struct LightFitter::Impl {
  explicit Impl(const LightFitSettings& settings);

  gl::Sampler rawNearest;              // raw depth, nearest: every pass's input and keep maps
  gl::Buffer light;                    // the ShadowfitLight block (light_block.hpp)
  CoarseKeepTest keepTest;             // S' and its min map (§3.2)
  std::unique_ptr<CasterGrid> grid;    // fit-counted's counting buffer (§3.2)
  ViewReduction reduction;             // §4.2
  FitPass fitPass;                     // §3.1, §3.4
  ShadowMapSet set;                    // the layers, their passes and the lookup's samplers
  LayerReadback readback;              // recentLayers()
  CoarseSkip coarseSkip;               // CoarsePass::Auto: S' left out while it keeps everything
  ViewTransforms view;                 // this frame's camera -> light reconstruction
};

struct LightFitterAccess {
  static LightFitter::Impl& of(const LightFitter& fitter) { return *fitter.impl_; }
};

}  // namespace shadowfit
