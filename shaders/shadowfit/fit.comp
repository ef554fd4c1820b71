#version 450 core
// One invocation: the reduction's bounds to the crop T in the light buffer (thesis §3.1, §3.4).
// With no kept pixel the crop stays the identity: the scene fit.
layout(local_size_x = 1) in;
#define SHADOWFIT_LIGHT_WRITABLE
#include "shadowfit/light_space.glsl"
#include "shadowfit/light_crop.glsl"

layout(std430, binding = 4) readonly buffer ShadowfitBounds {
  uint minBits[3];
  uint maxBits[3];
  uint count;
} bounds;

// x: fitted map resolution, y: padding in texels, z: 1 for tight depth, w: minimum extent.
layout(location = 0) uniform vec4 cropSettings;

void main() {
  uint count = bounds.count;
  vec3 lo = vec3(0.0), hi = vec3(0.0);
  if (count > 0u) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = shadowfitFloatFromOrderedBits(bounds.minBits[k]);
      hi[k] = shadowfitFloatFromOrderedBits(bounds.maxBits[k]);
    }
  }
  ShadowfitCrop crop = shadowfitComputeCrop(lo, hi, count, cropSettings.x, cropSettings.y, cropSettings.z > 0.5,
                                            cropSettings.w);
  shadowfitLight.cropScale = vec4(crop.scale, 0.0);
  shadowfitLight.cropBias = vec4(crop.bias, crop.fitted ? 1.0 : 0.0);
  shadowfitLight.boundsMin = vec4(lo, float(count));
  shadowfitLight.boundsMax = vec4(hi, 0.0);
}
