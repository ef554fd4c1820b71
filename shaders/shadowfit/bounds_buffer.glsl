// The reduction's output (reduce.comp) and the fit pass's input (fit.comp): the view-depth range
// of the pixels the light reaches (depth partitions only) and one light-space box per layer, all
// as order-preserving uints. Mirrors BoundsGpu in src/shadow/light_fitter.cpp.
struct ShadowfitLayerBounds {
  uint minBits[3];
  uint maxBits[3];
  uint count;
  uint unused;
};

layout(std430, binding = 4) buffer ShadowfitBounds {
  uint rangeMinBits;
  uint rangeMaxBits;
  uint rangeCount;
  uint rangeUnused;
  ShadowfitLayerBounds layers[SHADOWFIT_MAX_LAYERS];
} bounds;
