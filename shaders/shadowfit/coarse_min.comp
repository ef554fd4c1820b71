#version 450 core
// The keep test's S' made cheap (fit-shadowed, KeepTest::MinMap): one pass at S' resolution
// writes, per S' texel, the nearest stored depth of its 3 x 3 neighbourhood. A camera pixel then
// needs one fetch instead of nine: "some texel of the neighbourhood is in front of the pixel by
// more than the tolerance" is "the nearest of them is" (keep_pixel.glsl), the same pixels kept.
// fit-counted runs it on its caster grid (SHADOWFIT_MIN_FROM_GRID).
layout(local_size_x = 8, local_size_y = 8) in;
#include "shadowfit/bindings.glsl"

#ifdef SHADOWFIT_MIN_FROM_GRID
// fit-counted: the caster grid (caster_grid.comp) instead of S'; an empty cell holds no caster.
layout(binding = SHADOWFIT_COARSE_DEPTH_UNIT) uniform usampler2D shadowfitCasterGrid;
float storedDepth(ivec2 texel) {
  uint bits = texelFetch(shadowfitCasterGrid, texel, 0).r;
  return bits == 0xFFFFFFFFu ? 1.0 : uintBitsToFloat(bits);
}
#else
layout(binding = SHADOWFIT_COARSE_DEPTH_UNIT) uniform sampler2D shadowfitCoarseDepth;  // S', raw
float storedDepth(ivec2 texel) { return texelFetch(shadowfitCoarseDepth, texel, 0).r; }
#endif
layout(r32f, binding = SHADOWFIT_CONTROL_IMAGE_UNIT) uniform writeonly image2D shadowfitCoarseMinOut;

void main() {
  ivec2 size = imageSize(shadowfitCoarseMinOut);
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, size))) return;
  float nearest = 1.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      nearest = min(nearest, storedDepth(clamp(texel + ivec2(dx, dy), ivec2(0), size - 1)));
  imageStore(shadowfitCoarseMinOut, texel, vec4(nearest));
}
