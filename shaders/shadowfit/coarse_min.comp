#version 450 core
// The keep test's one-fetch map (keep_pixel.glsl with SHADOWFIT_KEEP_MIN_MAP), at S' resolution.
//  - fit-shadowed (KeepTest::MinMap): per S' texel the nearest stored depth of its 3 x 3
//    neighbourhood. A camera pixel then needs one fetch instead of nine: "some texel of the
//    neighbourhood is in front of the pixel by more than the tolerance" is "the nearest of them
//    is", the same pixels kept.
//  - fit-counted, four passes: SHADOWFIT_MIN_FROM_GRID takes the caster grid (caster_grid.comp)
//    to each pair cell's nearest depth (1 elsewhere); SHADOWFIT_MIN_BLOCK B takes the minimum of
//    each B x B block (the spread is coarse anyway: 1/B^2 of the cells to spread); then
//    SHADOWFIT_MIN_AXIS 1 and 2 spread it over SHADOWFIT_MIN_RADIUS blocks along x, then y (a
//    square minimum in two cheap passes): the camera sees about half of a caster's light-space
//    footprint (its side facing the camera), and the spread lets the nearest visible part stand
//    for the rest.
layout(local_size_x = 8, local_size_y = 8) in;
#include "shadowfit/bindings.glsl"
#ifndef SHADOWFIT_MIN_RADIUS
#define SHADOWFIT_MIN_RADIUS 1
#endif
#ifndef SHADOWFIT_MIN_AXIS
#define SHADOWFIT_MIN_AXIS 0  // 0: the square, 1: along x, 2: along y
#endif

#ifdef SHADOWFIT_MIN_FROM_GRID
// Pair cells only: those whose nearest and farthest visible samples lie apart by more than the
// tolerance (a caster over a receiver); the others (empty, or one surface however sloped) hold
// no caster.
#include "shadowfit/light_space.glsl"
layout(binding = SHADOWFIT_COARSE_DEPTH_UNIT) uniform usampler2D shadowfitCasterGrid;
float storedDepth(ivec2 texel) {
  int cells = textureSize(shadowfitCasterGrid, 0).x / 2;
  uint nearestBits = texelFetch(shadowfitCasterGrid, texel, 0).r;
  if (nearestBits == 0xFFFFFFFFu) return 1.0;
  float nearest = uintBitsToFloat(nearestBits);
  float farthest = uintBitsToFloat(texelFetch(shadowfitCasterGrid, texel + ivec2(cells, 0), 0).r);
  return farthest - nearest > shadowfitKeepTolerance(shadowfitDistanceFromDepth(nearest), 0) ? nearest : 1.0;
}
#else
// S' raw, or the previous pass of fit-counted's spread.
layout(binding = SHADOWFIT_COARSE_DEPTH_UNIT) uniform sampler2D shadowfitCoarseDepth;
float storedDepth(ivec2 texel) { return texelFetch(shadowfitCoarseDepth, texel, 0).r; }
#endif
#ifdef SHADOWFIT_MIN_WITH_RAW
// pcss's penumbra keep test (keep_pixel.glsl, SHADOWFIT_KEEP_PENUMBRA): S' itself in r, the minimum in g.
layout(rg32f, binding = SHADOWFIT_CONTROL_IMAGE_UNIT) uniform writeonly image2D shadowfitCoarseMinOut;
#else
layout(r32f, binding = SHADOWFIT_CONTROL_IMAGE_UNIT) uniform writeonly image2D shadowfitCoarseMinOut;
#endif

void main() {
  ivec2 size = imageSize(shadowfitCoarseMinOut);
  ivec2 texel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(texel, size))) return;
  float nearest = 1.0;
#ifdef SHADOWFIT_MIN_BLOCK
  ivec2 inputSize = textureSize(shadowfitCoarseDepth, 0);
  for (int dy = 0; dy < SHADOWFIT_MIN_BLOCK; ++dy)
    for (int dx = 0; dx < SHADOWFIT_MIN_BLOCK; ++dx)
      nearest = min(nearest, storedDepth(min(texel * SHADOWFIT_MIN_BLOCK + ivec2(dx, dy), inputSize - 1)));
#else
  const int rx = SHADOWFIT_MIN_AXIS == 2 ? 0 : SHADOWFIT_MIN_RADIUS;
  const int ry = SHADOWFIT_MIN_AXIS == 1 ? 0 : SHADOWFIT_MIN_RADIUS;
  for (int dy = -ry; dy <= ry; ++dy)
    for (int dx = -rx; dx <= rx; ++dx)
      nearest = min(nearest, storedDepth(clamp(texel + ivec2(dx, dy), ivec2(0), size - 1)));
#endif
#ifdef SHADOWFIT_MIN_WITH_RAW
  imageStore(shadowfitCoarseMinOut, texel, vec4(storedDepth(texel), nearest, 0.0, 0.0));
#else
  imageStore(shadowfitCoarseMinOut, texel, vec4(nearest));
#endif
}
