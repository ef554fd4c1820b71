#version 450 core
// The bounding box of the kept camera pixels in scene-fit light coordinates (thesis §4.2), as
// order-preserving uints so that atomicMin/atomicMax give float min/max. Each invocation covers
// tilePixels pixels, strided so neighbouring invocations read neighbouring pixels; the work group
// combines in shared memory; one atomic per group and component reaches the bounds buffer.
// Defines: SHADOWFIT_SOURCE_DEPTH (reconstruct from camera depth; else read the control
// texture), SHADOWFIT_SINGLE_GROUP (the thesis' one 1024-thread group), SHADOWFIT_FIT_SHADOWED,
// SHADOWFIT_WRITE_CONTROL (also store each pixel's coordinates: the CPU path and tests read them).
#ifdef SHADOWFIT_SINGLE_GROUP
layout(local_size_x = 32, local_size_y = 32) in;
#else
layout(local_size_x = 16, local_size_y = 16) in;
#endif
#include "shadowfit/light_space.glsl"
#include "shadowfit/keep_pixel.glsl"
#include "shadowfit/light_crop.glsl"

layout(std430, binding = 4) buffer ShadowfitBounds {
  uint minBits[3];
  uint maxBits[3];
  uint count;
} bounds;

layout(binding = 4) uniform sampler2D shadowfitInput;   // control texture, or camera depth
// SHADOWFIT_SOURCE_DEPTH: see shadowfitBaseLightFromCameraClip.
layout(location = 0) uniform mat4 worldFromCameraClip;
layout(location = 2) uniform mat4 lightClipFromWorld;
layout(location = 3) uniform vec4 lightViewZRow;
layout(location = 1) uniform ivec2 tilePixels;
#ifdef SHADOWFIT_WRITE_CONTROL
layout(rgba32f, binding = 0) uniform writeonly image2D shadowfitControlOut;
#endif

shared uint sharedMin[3];
shared uint sharedMax[3];
shared uint sharedCount;

bool pixelCoords(ivec2 pixel, ivec2 size, out vec3 coords) {
  coords = vec3(0.0);
#ifdef SHADOWFIT_SOURCE_DEPTH
  float depth = texelFetch(shadowfitInput, pixel, 0).r;
  if (depth >= 1.0) return false;  // sky
  vec2 ndc = (vec2(pixel) + 0.5) / vec2(size) * 2.0 - 1.0;
  ShadowfitBaseLight b =
      shadowfitBaseLightFromCameraClip(vec4(ndc, depth, 1.0), worldFromCameraClip, lightClipFromWorld, lightViewZRow);
  coords = b.coords;
  return shadowfitKeepPixel(b);
#else
  vec4 control = texelFetch(shadowfitInput, pixel, 0);
  coords = control.xyz;
  return control.w > 0.5;
#endif
}

void main() {
  if (gl_LocalInvocationIndex == 0u) {
    for (int k = 0; k < 3; ++k) {
      sharedMin[k] = 0xFFFFFFFFu;
      sharedMax[k] = 0u;
    }
    sharedCount = 0u;
  }
  barrier();
  ivec2 size = textureSize(shadowfitInput, 0);
  ivec2 groupSize = ivec2(gl_WorkGroupSize.xy);
  ivec2 origin = ivec2(gl_WorkGroupID.xy) * groupSize * tilePixels + ivec2(gl_LocalInvocationID.xy);
  uvec3 lo = uvec3(0xFFFFFFFFu), hi = uvec3(0u);
  uint n = 0u;
  for (int j = 0; j < tilePixels.y; ++j) {
    for (int i = 0; i < tilePixels.x; ++i) {
      ivec2 pixel = origin + ivec2(i, j) * groupSize;
      if (any(greaterThanEqual(pixel, size))) continue;
      vec3 coords;
      bool keep = pixelCoords(pixel, size, coords);
#ifdef SHADOWFIT_WRITE_CONTROL
      imageStore(shadowfitControlOut, pixel, vec4(coords, keep ? 1.0 : 0.0));
#endif
      if (!keep) continue;
      uvec3 bits = uvec3(shadowfitOrderedBits(coords.x), shadowfitOrderedBits(coords.y), shadowfitOrderedBits(coords.z));
      lo = min(lo, bits);
      hi = max(hi, bits);
      ++n;
    }
  }
  if (n > 0u) {
    for (int k = 0; k < 3; ++k) {
      atomicMin(sharedMin[k], lo[k]);
      atomicMax(sharedMax[k], hi[k]);
    }
    atomicAdd(sharedCount, n);
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u && sharedCount > 0u) {
    for (int k = 0; k < 3; ++k) {
      atomicMin(bounds.minBits[k], sharedMin[k]);
      atomicMax(bounds.maxBits[k], sharedMax[k]);
    }
    atomicAdd(bounds.count, sharedCount);
  }
}
