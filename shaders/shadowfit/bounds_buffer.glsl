// The reduction's output (reduce.comp) and the fit pass's input (fit.comp), all as
// order-preserving uints: boxes of light coordinates x, y, z and, as a fourth component, the
// camera's view depth. Mirrors BoundsGpu in src/shadow/view_reduction.hpp.
#include "shadowfit/bindings.glsl"

struct ShadowfitBox {
  uint minBits[4];
  uint maxBits[4];
  uint count;
  uint seen;  // kept[0] only: the visible (geometry) pixels the reduction looked at (fit-shadowed's keep share)
  uint unused[2];
};

layout(std430, binding = SHADOWFIT_BOUNDS_BINDING) buffer ShadowfitBounds {
  ShadowfitBox kept[6];                       // every kept pixel, per cube face (sun, spot: kept[0]);
                                              // sets of K > 1 a face only: the first dispatch
  ShadowfitBox layers[SHADOWFIT_MAX_LAYERS];  // per depth partition (K = 1: the one map)
  ShadowfitBox tiles[SHADOWFIT_MAX_LAYERS];   // per light-space tile (SHADOWFIT_LIGHT_TILES)
} bounds;
