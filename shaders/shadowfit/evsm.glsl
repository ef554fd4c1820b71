// Exponential variance shadow maps (Lauritzen; as Filament and Unity HDRP ship them): each
// texel's depth is warped by exp(c x) and -exp(-c x) (x = 2 depth - 1) and stored as the four
// moments of the two warps; blurred (evsm_moments.comp), the moments give a Chebyshev upper bound
// on the lit share of the footprint for each warp, and the smaller bound is the factor. The bound
// overestimates where several depths overlap (a receiver behind two casters): light leaking, which
// the bleed reduction trades against darker penumbrae by cutting the bottom `bleed` of the factor
// and stretching the rest (LightFitSettings::evsmBleed). 32-bit moments hold the exponents of
// MJP's sample (40 and 5). The set's fitted depth (with its bias) is what is warped.
#ifndef SHADOWFIT_EVSM_GLSL
#define SHADOWFIT_EVSM_GLSL

const float kShadowfitEvsmPositive = 40.0;
const float kShadowfitEvsmNegative = 5.0;

// The two warps of a depth in [0, 1].
vec2 shadowfitEvsmWarp(float depth) {
  float x = 2.0 * clamp(depth, 0.0, 1.0) - 1.0;
  return vec2(exp(kShadowfitEvsmPositive * x), -exp(-kShadowfitEvsmNegative * x));
}

// What a texel of the moment map holds before the blur.
vec4 shadowfitEvsmMoments(float depth) {
  vec2 w = shadowfitEvsmWarp(depth);
  return vec4(w.x, w.x * w.x, w.y, w.y * w.y);
}

// Chebyshev's one-sided bound on the share of the footprint at or behind `t`, given its mean and
// mean square; `minVariance` keeps a flat receiver from shadowing itself by rounding.
float shadowfitChebyshev(vec2 moments, float t, float minVariance) {
  if (t <= moments.x) return 1.0;
  float variance = max(moments.y - moments.x * moments.x, minVariance);
  float d = t - moments.x;
  return variance / (variance + d * d);
}

// The factor at uv (u, v, layer) of the blurred moments for a receiver at fitted depth `reference`.
float shadowfitEvsmShadow(sampler2DArray moments, vec3 uv, float reference, float bleed) {
  vec4 m = texture(moments, uv);
  vec2 w = shadowfitEvsmWarp(reference);
  // The variance floor: the warp's slope over 1e-4 of the depth range, squared.
  vec2 slope = 2.0e-4 * vec2(kShadowfitEvsmPositive * w.x, kShadowfitEvsmNegative * -w.y);
  float lit = min(shadowfitChebyshev(m.xy, w.x, slope.x * slope.x), shadowfitChebyshev(m.zw, w.y, slope.y * slope.y));
  return clamp((lit - bleed) / max(1.0 - bleed, 1e-6), 0.0, 1.0);
}
#endif
