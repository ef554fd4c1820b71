#version 450 core
// The evsm filter's moment map (evsm.glsl): per layer of the set, each depth texel warped into
// its four moments and blurred by a separable 7-tap Gaussian (sigma 7/4, gauss7's): with
// SHADOWFIT_EVSM_FROM_DEPTH from the set's depth along x, then without it along y. A footprint
// past the layer's edge repeats the edge texel.
layout(local_size_x = 8, local_size_y = 8) in;
#include "shadowfit/bindings.glsl"
#include "shadowfit/evsm.glsl"
layout(binding = SHADOWFIT_MOMENTS_UNIT) uniform sampler2DArray shadowfitEvsmSource;
layout(rgba32f, binding = SHADOWFIT_CONTROL_IMAGE_UNIT) uniform writeonly image2DArray shadowfitEvsmTarget;

void main() {
  ivec3 size = imageSize(shadowfitEvsmTarget);
  ivec3 texel = ivec3(gl_GlobalInvocationID);
  if (any(greaterThanEqual(texel, size))) return;
  const float sigma = 7.0 / 4.0;
  vec4 sum = vec4(0.0);
  float total = 0.0;
  for (int k = -3; k <= 3; ++k) {
    float w = exp(-float(k * k) / (2.0 * sigma * sigma));
#ifdef SHADOWFIT_EVSM_FROM_DEPTH
    ivec3 at = ivec3(clamp(texel.x + k, 0, size.x - 1), texel.y, texel.z);
    sum += w * shadowfitEvsmMoments(texelFetch(shadowfitEvsmSource, at, 0).r);
#else
    ivec3 at = ivec3(texel.x, clamp(texel.y + k, 0, size.y - 1), texel.z);
    sum += w * texelFetch(shadowfitEvsmSource, at, 0);
#endif
    total += w;
  }
  imageStore(shadowfitEvsmTarget, texel, sum / total);
}
