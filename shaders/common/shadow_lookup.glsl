// Shadow-map lookup (thesis Ch. 2, with the crop T of §3.1 applied to every lookup and the
// post-filters of §4.3): a depth comparison, point-sampled or filtered, with a bias that follows
// the fit. Needs common/frame.glsl and shadowfit/light_space.glsl. The fitted map is on texture
// unit 0 and S' (fit-shadowed) on unit 2, both depth textures with GL_COMPARE_REF_TO_TEXTURE and
// nearest filtering. SHADOWFIT_FILTER_SIZE: 0 point, 1 bilinear, 3..9 PCF (Gaussian with
// SHADOWFIT_FILTER_GAUSSIAN 1).
#include "shadowfit/filters.glsl"
#ifndef SHADOWFIT_FILTER_SIZE
#define SHADOWFIT_FILTER_SIZE 0
#define SHADOWFIT_FILTER_GAUSSIAN 0
#endif

layout(binding = 0) uniform sampler2DShadow shadowMap;
layout(binding = 2) uniform sampler2DShadow shadowfitCoarseMap;

// Texels the filter footprint reaches beyond the sample's own texel.
const float kShadowFilterRadius = SHADOWFIT_FILTER_SIZE == 0 ? 0.0 : (SHADOWFIT_FILTER_SIZE == 1 ? 1.0 : 0.5 * float(SHADOWFIT_FILTER_SIZE + 1));

// The receiver moved to where it is compared: along its normal by normalOffset * (1 - N.L)
// texels, then toward the light by constant + slope * tan(theta) texels, both times the
// footprint (1 + radius) and the map's texel size at the receiver under the current fit, since a
// sample compares against depths up to radius + 1/2 texels away.
vec3 shadowBiasedPosition(vec3 wsPosition, vec3 wsNormal, vec3 wsToLight, float NdotL, float texelSize) {
  float tanTheta = min(sqrt(max(1.0 - NdotL * NdotL, 0.0)) / max(NdotL, 1e-3), 10.0);
  float footprint = 1.0 + kShadowFilterRadius;
  vec3 offsetNormal = wsNormal * (texelSize * frame.shadowNormalOffset.x * (1.0 - NdotL) * footprint);
  float towardLight = texelSize * (frame.shadowBias.x + frame.shadowBias.y * tanTheta) * footprint;
  return wsPosition + offsetNormal + wsToLight * towardLight;
}

float shadowCompare(sampler2DShadow map, vec2 uv, float reference) {
#if SHADOWFIT_FILTER_SIZE == 0
  return texture(map, vec3(uv, reference));
#else
  return shadowfitFilteredShadow(map, uv, reference, SHADOWFIT_FILTER_SIZE, SHADOWFIT_FILTER_GAUSSIAN != 0);
#endif
}

// The shadow factor: 1 lit, 0 shadowed, between for filtered edges. `served` tells whether the
// fitted map answered; receivers outside it count as lit, or ask S' when frame.shadowBias.z says so.
float shadowVisibility(vec3 wsPosition, vec3 wsNormal, vec3 wsToLight, float NdotL, out bool served) {
  served = false;
  float distance = shadowfitBaseLight(wsPosition).distance;
  float texel = shadowfitTexelSize(distance);
  ShadowfitBaseLight b = shadowfitBaseLight(shadowBiasedPosition(wsPosition, wsNormal, wsToLight, NdotL, texel));
  if (!b.inFront) return 1.0;
  vec3 fitted = shadowfitFittedCoords(b.coords);
  if (all(lessThanEqual(abs(fitted.xy), vec2(1.0)))) {
    served = true;
    if (fitted.z > 1.0) return 1.0;
    // With a tight depth range the bias can carry a receiver in front of the near plane, where
    // only casters pancaked to depth 0 live (thesis §3.4): compare from just behind it, so they
    // still shadow and the receiver's own depth still lights it.
    return shadowCompare(shadowMap, fitted.xy * 0.5 + 0.5, max(fitted.z, 1e-6));
  }
  if (frame.shadowBias.z < 0.5) return 1.0;
  float coarseTexel = (shadowfitLight.baseTexel.x + shadowfitLight.baseTexel.y * distance) * frame.shadowBias.w;
  vec3 coarse = shadowfitBaseLight(shadowBiasedPosition(wsPosition, wsNormal, wsToLight, NdotL, coarseTexel)).coords;
  if (any(greaterThan(abs(coarse.xy), vec2(1.0))) || coarse.z > 1.0) return 1.0;
  return shadowCompare(shadowfitCoarseMap, coarse.xy * 0.5 + 0.5, coarse.z);
}
