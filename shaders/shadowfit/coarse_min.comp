#version 450 core
// The keep test's S' made cheap (fit-shadowed, KeepTest::MinMap): one pass at S' resolution
// writes, per S' texel, the nearest stored depth of its 3 x 3 neighbourhood. A camera pixel then
// needs one fetch instead of nine: "some texel of the neighbourhood is in front of the pixel by
// more than the tolerance" is "the nearest of them is" (keep_pixel.glsl), the same pixels kept.
layout(local_size_x = 8, local_size_y = 8) in;
#include "shadowfit/bindings.glsl"

layout(binding = SHADOWFIT_COARSE_DEPTH_UNIT) uniform sampler2D shadowfitCoarseDepth;  // S', raw
layout(r32f, binding = SHADOWFIT_CONTROL_IMAGE_UNIT) uniform writeonly image2D shadowfitCoarseMinOut;

void main() {
  ivec2 size = textureSize(shadowfitCoarseDepth, 0);
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, size))) return;
  float nearest = 1.0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      nearest = min(nearest, texelFetch(shadowfitCoarseDepth, clamp(texel + ivec2(dx, dy), ivec2(0), size - 1), 0).r);
  imageStore(shadowfitCoarseMinOut, texel, vec4(nearest));
}
