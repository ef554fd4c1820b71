// Which camera pixels the reduction keeps (thesis §3.1, §3.2).
// Fit-shadowed (SHADOWFIT_FIT_SHADOWED) reads the coarse light pass S' raw (no comparison) on
// texture unit SHADOWFIT_COARSE_DEPTH_UNIT: a pixel is left out only when every texel of its 3x3
// S' neighbourhood says it is lit, so S' texels at shadow boundaries never drop a pixel that may
// be shadowed. With SHADOWFIT_KEEP_MIN_MAP (KeepTest::MinMap) the unit holds instead S''s 3x3
// minimum (coarse_min.comp, once per frame at S' resolution): one fetch per pixel, the same test;
// fit-counted (also SHADOWFIT_FIT_SHADOWED) puts its caster grid's spread pair cells there.
#include "shadowfit/light_space.glsl"
#ifdef SHADOWFIT_FIT_SHADOWED
layout(binding = SHADOWFIT_COARSE_DEPTH_UNIT) uniform sampler2D shadowfitCoarseDepth;
#endif

// False for pixels the light cannot reach: behind a spot, outside the scene fit's frustum.
bool shadowfitLightReaches(ShadowfitBaseLight b) {
  if (!b.inFront || any(isnan(b.coords)) || any(isinf(b.coords))) return false;
  return all(lessThanEqual(abs(b.coords.xy), vec2(1.0)));
}

// What the reduction keeps: pixels the light reaches and, in fit-shadowed, that S' does not call
// clearly lit.
bool shadowfitKeepPixel(ShadowfitBaseLight b) {
  if (!shadowfitLightReaches(b)) return false;
#ifdef SHADOWFIT_FIT_SHADOWED
  // A point light's S' is an atlas of its six faces, 3 across and 2 down; the neighbourhood may
  // reach into the next face's tile at a tile's edge, which only keeps more pixels.
  ivec2 size = textureSize(shadowfitCoarseDepth, 0);
  ivec2 tile = shadowfitIsCube() ? size / ivec2(3, 2) : size;
  ivec2 origin = shadowfitIsCube() ? ivec2(b.face % 3, b.face / 3) * tile : ivec2(0);
  ivec2 texel = origin + clamp(ivec2(floor((b.coords.xy * 0.5 + 0.5) * vec2(tile))), ivec2(0), tile - 1);
  float tolerance = shadowfitKeepTolerance(b.distance, b.face);
#ifdef SHADOWFIT_KEEP_MIN_MAP
  float nearest = texelFetch(shadowfitCoarseDepth, clamp(texel, ivec2(0), size - 1), 0).r;
  return b.coords.z > nearest + tolerance;  // something within a texel is in front: keep
#else
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      float stored = texelFetch(shadowfitCoarseDepth, clamp(texel + ivec2(dx, dy), ivec2(0), size - 1), 0).r;
      if (b.coords.z > stored + tolerance) return true;  // possibly shadowed here: keep
    }
  }
  return false;
#endif
#else
  return true;
#endif
}

// What a control texture texel holds in w (control.frag, and the reduction's control copy): the
// pixel's view depth where the reduction keeps the pixel (depth partitions split it), 0 where it
// does not (sky, pixels the light cannot reach, and in fit-shadowed pixels S' calls lit).
float shadowfitControlW(ShadowfitBaseLight b, float viewDepth) {
  return shadowfitKeepPixel(b) ? viewDepth : 0.0;
}
