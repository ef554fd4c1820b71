#version 450 core
// One invocation per layer: the reduction's bounds to the layer's crop T in the light buffer
// (thesis §3.1, §3.4). A layer with no kept pixel is switched off, its crop set to throw every
// caster outside the map; when no layer has any, layer 0 falls back to the scene fit (the
// identity crop), as the single map always has.
layout(local_size_x = 8) in;
#define SHADOWFIT_LIGHT_WRITABLE
#include "shadowfit/light_space.glsl"
#include "shadowfit/light_crop.glsl"
#include "shadowfit/bounds_buffer.glsl"

// x: fitted map resolution, y: padding in texels, z: 1 for tight depth, w: minimum extent.
layout(location = 0) uniform vec4 cropSettings;

void main() {
  int k = int(gl_GlobalInvocationID.x);
  int count = shadowfitLayerCount();
  if (k >= count) return;
  uint kept = bounds.layers[k].count;
  uint anyKept = 0u;
  for (int i = 0; i < count; ++i) anyKept += bounds.layers[i].count;
  vec3 lo = vec3(0.0), hi = vec3(0.0);
  if (kept > 0u) {
    for (int c = 0; c < 3; ++c) {
      lo[c] = shadowfitFloatFromOrderedBits(bounds.layers[k].minBits[c]);
      hi[c] = shadowfitFloatFromOrderedBits(bounds.layers[k].maxBits[c]);
    }
  }
  ShadowfitCrop crop = shadowfitComputeCrop(lo, hi, kept, cropSettings.x, cropSettings.y, cropSettings.z > 0.5,
                                            cropSettings.w);
  bool used = kept > 0u || (k == 0 && anyKept == 0u);
  shadowfitLight.cropScale[k] = used ? vec4(crop.scale, 1.0) : vec4(0.0, 0.0, 1.0, 0.0);
  shadowfitLight.cropBias[k] = used ? vec4(crop.bias, crop.fitted ? 1.0 : 0.0) : vec4(2.0, 2.0, 0.0, 0.0);
  float split = 0.0;
  if (count > 1 && bounds.rangeCount > 0u) {
    float rangeLo = shadowfitFloatFromOrderedBits(bounds.rangeMinBits);
    float rangeHi = shadowfitFloatFromOrderedBits(bounds.rangeMaxBits);
    split = shadowfitPartitionSplit(rangeLo, rangeHi, k, count);
    if (k == 0) shadowfitLight.layerParams.zw = vec2(rangeLo, rangeHi);
  }
  shadowfitLight.boundsMin[k] = vec4(lo, float(kept));
  shadowfitLight.boundsMax[k] = vec4(hi, split);
}
