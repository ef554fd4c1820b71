#version 450 core
// The bounding boxes of the kept camera pixels in scene-fit light coordinates (thesis §4.2), one
// per layer of the shadow-map set, as order-preserving uints so that atomicMin/atomicMax give
// float min/max. Each invocation covers tilePixels pixels, strided so neighbouring invocations
// read neighbouring pixels; the work group combines in shared memory; one atomic per group, layer
// and component reaches the bounds buffer.
// With K = SHADOWFIT_LAYERS > 1 the layers are depth partitions (SDSM, Lauritzen et al. 2010): a
// first dispatch (SHADOWFIT_REDUCE_RANGE) reduces the view-depth range of the pixels the reduction
// keeps, the second splits that range logarithmically (shadowfitPartitionSplit) and sends each
// kept pixel to its partition's box. Fit-shadowed splits the depths of the pixels S' may shadow,
// not of all visible ones: on the default path that lowered fit-shadowed@4x1024's mismatch from
// 0.100% to 0.092% and its undersampled share from 8.4% to 6.5% (no partition is spent on a depth
// band without shadow), for a second keep test in the range pass.
// Defines: SHADOWFIT_SOURCE_DEPTH (reconstruct from camera depth; else read the control
// texture), SHADOWFIT_SINGLE_GROUP (the thesis' one 1024-thread group), SHADOWFIT_FIT_SHADOWED,
// SHADOWFIT_WRITE_CONTROL (also store each pixel's control texel: the CPU path and tests read them).
#ifdef SHADOWFIT_SINGLE_GROUP
layout(local_size_x = 32, local_size_y = 32) in;
#else
layout(local_size_x = 16, local_size_y = 16) in;
#endif
#ifndef SHADOWFIT_LAYERS
#define SHADOWFIT_LAYERS 1
#endif
#include "shadowfit/light_space.glsl"
#include "shadowfit/keep_pixel.glsl"
#include "shadowfit/light_crop.glsl"
#include "shadowfit/bounds_buffer.glsl"

layout(binding = 4) uniform sampler2D shadowfitInput;   // control texture, or camera depth
// SHADOWFIT_SOURCE_DEPTH: see shadowfitBaseLightPremultiplied.
layout(location = 0) uniform mat4 worldFromCameraClip;
layout(location = 2) uniform mat4 lightClipFromWorld;
layout(location = 3) uniform vec4 lightViewZRow;
layout(location = 1) uniform ivec2 tilePixels;
#ifdef SHADOWFIT_WRITE_CONTROL
layout(rgba32f, binding = 0) uniform writeonly image2D shadowfitControlOut;
#endif

#ifdef SHADOWFIT_REDUCE_RANGE
#define REDUCED 1
#else
#define REDUCED SHADOWFIT_LAYERS
#endif
shared uint sharedMin[REDUCED * 3];
shared uint sharedMax[REDUCED * 3];
shared uint sharedCount[REDUCED];

// The pixel's control texel: scene-fit coordinates and shadowfitControlW's view depth.
vec4 pixelControl(ivec2 pixel, ivec2 size) {
#ifdef SHADOWFIT_SOURCE_DEPTH
  float depth = texelFetch(shadowfitInput, pixel, 0).r;
  if (depth >= 1.0) return vec4(0.0);  // sky
  vec2 ndc = (vec2(pixel) + 0.5) / vec2(size) * 2.0 - 1.0;
  vec3 wsPosition = shadowfitWorldFromCameraClip(vec4(ndc, depth, 1.0), worldFromCameraClip);
  ShadowfitBaseLight b = shadowfitBaseLightPremultiplied(wsPosition, lightClipFromWorld, lightViewZRow);
  return vec4(b.coords, shadowfitControlW(b, shadowfitViewDepth(wsPosition)));
#else
  return texelFetch(shadowfitInput, pixel, 0);
#endif
}

void main() {
  if (gl_LocalInvocationIndex == 0u) {
    for (int i = 0; i < REDUCED * 3; ++i) {
      sharedMin[i] = 0xFFFFFFFFu;
      sharedMax[i] = 0u;
    }
    for (int k = 0; k < REDUCED; ++k) sharedCount[k] = 0u;
  }
  barrier();
#if SHADOWFIT_LAYERS > 1 && !defined(SHADOWFIT_REDUCE_RANGE)
  // The far end of every partition but the last, from the range the first dispatch reduced.
  float rangeLo = shadowfitFloatFromOrderedBits(bounds.rangeMinBits);
  float rangeHi = shadowfitFloatFromOrderedBits(bounds.rangeMaxBits);
  float splits[SHADOWFIT_LAYERS];
  for (int k = 0; k < SHADOWFIT_LAYERS; ++k) splits[k] = shadowfitPartitionSplit(rangeLo, rangeHi, k, SHADOWFIT_LAYERS);
#endif
  ivec2 size = textureSize(shadowfitInput, 0);
  ivec2 groupSize = ivec2(gl_WorkGroupSize.xy);
  ivec2 origin = ivec2(gl_WorkGroupID.xy) * groupSize * tilePixels + ivec2(gl_LocalInvocationID.xy);
  uvec3 lo[REDUCED], hi[REDUCED];
  uint n[REDUCED];
  for (int k = 0; k < REDUCED; ++k) {
    lo[k] = uvec3(0xFFFFFFFFu);
    hi[k] = uvec3(0u);
    n[k] = 0u;
  }
  for (int j = 0; j < tilePixels.y; ++j) {
    for (int i = 0; i < tilePixels.x; ++i) {
      ivec2 pixel = origin + ivec2(i, j) * groupSize;
      if (any(greaterThanEqual(pixel, size))) continue;
      vec4 control = pixelControl(pixel, size);
#ifdef SHADOWFIT_WRITE_CONTROL
      imageStore(shadowfitControlOut, pixel, control);
#endif
#ifdef SHADOWFIT_REDUCE_RANGE
      if (!(control.w > 0.0)) continue;
      uint depthBits = shadowfitOrderedBits(control.w);
      lo[0].x = min(lo[0].x, depthBits);
      hi[0].x = max(hi[0].x, depthBits);
      ++n[0];
#else
      if (!(control.w > 0.0)) continue;
      int layer = 0;
#if SHADOWFIT_LAYERS > 1
      for (int k = 0; k + 1 < SHADOWFIT_LAYERS; ++k)
        if (control.w >= splits[k]) layer = k + 1;
#endif
      uvec3 bits = uvec3(shadowfitOrderedBits(control.x), shadowfitOrderedBits(control.y), shadowfitOrderedBits(control.z));
      lo[layer] = min(lo[layer], bits);
      hi[layer] = max(hi[layer], bits);
      ++n[layer];
#endif
    }
  }
  for (int k = 0; k < REDUCED; ++k) {
    if (n[k] == 0u) continue;
    for (int c = 0; c < 3; ++c) {
      atomicMin(sharedMin[k * 3 + c], lo[k][c]);
      atomicMax(sharedMax[k * 3 + c], hi[k][c]);
    }
    atomicAdd(sharedCount[k], n[k]);
  }
  barrier();
  if (gl_LocalInvocationIndex != 0u) return;
#ifdef SHADOWFIT_REDUCE_RANGE
  if (sharedCount[0] > 0u) {
    atomicMin(bounds.rangeMinBits, sharedMin[0]);
    atomicMax(bounds.rangeMaxBits, sharedMax[0]);
    atomicAdd(bounds.rangeCount, sharedCount[0]);
  }
#else
  for (int k = 0; k < REDUCED; ++k) {
    if (sharedCount[k] == 0u) continue;
    for (int c = 0; c < 3; ++c) {
      atomicMin(bounds.layers[k].minBits[c], sharedMin[k * 3 + c]);
      atomicMax(bounds.layers[k].maxBits[c], sharedMax[k * 3 + c]);
    }
    atomicAdd(bounds.layers[k].count, sharedCount[k]);
  }
#endif
}
