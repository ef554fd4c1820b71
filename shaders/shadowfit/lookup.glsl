// The shadow lookup an engine's shading includes (thesis Ch. 2, with the crop T of §3.1 applied to
// every lookup and the post-filters of §4.3): a depth comparison, point-sampled or filtered, with
// a bias in fitted texels that follows the fit, the receiver plane, the layer choice of a set and
// the policy outside the fit. It reads the light buffer the library fills (light_space.glsl: the
// bias and options come from LightFitSettings) and the fitter's shadow-map set (a depth
// GL_TEXTURE_2D_ARRAY, one layer per partition, cascade or cube face) on three units: with
// comparison (SHADOWFIT_SHADOW_MAP_UNIT), raw for the filters (SHADOWFIT_SHADOW_DEPTH_UNIT) and with
// linear comparison for Castaño's kernels (SHADOWFIT_SHADOW_LINEAR_UNIT), plus S' for
// OutsideFit::CoarseMap (SHADOWFIT_COARSE_MAP_UNIT): LightFitter::bindLookup() binds them all with
// the library's samplers. Samplers a setting does not use are not declared. Compile through
// LightFitter::preprocess() (or with glslDefines() after #version): it sets the filter
// (SHADOWFIT_FILTER_SIZE 0 point, 1 bilinear, 3..9 PCF; SHADOWFIT_FILTER_GAUSSIAN,
// SHADOWFIT_FILTER_CASTANO, SHADOWFIT_FILTER_PCSS: pcss.glsl, SHADOWFIT_FILTER_EVSM: evsm.glsl,
// whose moments LightFitter::bindLookup() binds on SHADOWFIT_MOMENTS_UNIT) and the bindings. The entry point is shadowfitVisibility().
#ifndef SHADOWFIT_LOOKUP_GLSL
#define SHADOWFIT_LOOKUP_GLSL
#include "shadowfit/light_space.glsl"
#include "shadowfit/filters.glsl"
#include "shadowfit/pcss.glsl"
#include "shadowfit/evsm.glsl"
#ifndef SHADOWFIT_FILTER_SIZE
#define SHADOWFIT_FILTER_SIZE 0
#define SHADOWFIT_FILTER_GAUSSIAN 0
#endif
#ifndef SHADOWFIT_FILTER_CASTANO
#define SHADOWFIT_FILTER_CASTANO 0
#endif
#ifndef SHADOWFIT_FILTER_PCSS
#define SHADOWFIT_FILTER_PCSS 0
#endif
#ifndef SHADOWFIT_FILTER_EVSM
#define SHADOWFIT_FILTER_EVSM 0
#endif

layout(binding = SHADOWFIT_SHADOW_MAP_UNIT) uniform sampler2DArrayShadow shadowfitShadowMap;
#ifdef SHADOWFIT_OUTSIDE_COARSE_MAP
layout(binding = SHADOWFIT_COARSE_MAP_UNIT) uniform sampler2DShadow shadowfitCoarseMap;
#endif
layout(binding = SHADOWFIT_SHADOW_DEPTH_UNIT) uniform sampler2DArray shadowfitShadowMapDepth;
layout(binding = SHADOWFIT_SHADOW_LINEAR_UNIT) uniform sampler2DArrayShadow shadowfitShadowMapLinear;
#if SHADOWFIT_FILTER_EVSM
layout(binding = SHADOWFIT_MOMENTS_UNIT) uniform sampler2DArray shadowfitShadowMoments;  // evsm.glsl
#endif

// The footprint a layer must hold around a lookup: the filter's reach plus one texel.
const float kShadowfitFootprintTexels = SHADOWFIT_FILTER_SIZE == 0 ? 1.0 : float(SHADOWFIT_FILTER_SIZE / 2) + 2.0;

// The receiver moved to where it is compared: along its normal by normalOffset * (1 - N.L)
// texels, then toward the light by constant + slope * tan(theta) texels, in the map's texel
// size at the receiver under the current fit (a point sample can sit half a texel from the texel
// centre that recorded the depth). Filters add the receiver plane per texel (filters.glsl).
vec3 shadowfitBiasedPosition(vec3 wsPosition, vec3 wsNormal, vec3 wsToLight, float NdotL, float texelSize) {
  float tanTheta = min(sqrt(max(1.0 - NdotL * NdotL, 0.0)) / max(NdotL, 1e-3), 10.0);
  vec3 offsetNormal = wsNormal * (texelSize * shadowfitLight.biasNormalOffset * (1.0 - NdotL));
  float slope = shadowfitReceiverPlaneBias() ? 0.0 : shadowfitLight.biasSlope;  // the plane replaces it
  float towardLight = texelSize * (shadowfitLight.biasConstant + slope * tanTheta);
  return wsPosition + offsetNormal + wsToLight * towardLight;
}

// d(fitted depth) / d(fitted texel) along the receiver's plane, from the fitted coordinates of two
// tangent steps (exact for both projections and linear depth); 0 where the plane is edge-on.
vec2 shadowfitReceiverDepthGradient(vec3 wsPosition, vec3 wsNormal, float texelSize, vec3 fittedAtPosition, int layer) {
  vec3 t1 = normalize(cross(wsNormal, abs(wsNormal.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 t2 = cross(wsNormal, t1);
  float halfResolution = 0.5 * float(textureSize(shadowfitShadowMapDepth, 0).x);
  vec3 a = shadowfitFittedCoords(shadowfitBaseLightForLayer(wsPosition + t1 * texelSize, layer).coords, layer) - fittedAtPosition;
  vec3 b = shadowfitFittedCoords(shadowfitBaseLightForLayer(wsPosition + t2 * texelSize, layer).coords, layer) - fittedAtPosition;
  return shadowfitDepthPerTexel(a, b, halfResolution);
}

// The comparison at uv (u, v, layer) of the fitted set: point-sampled, or filtered along the
// receiver plane. `distance` is the receiver's light distance (pcss sizes its penumbra by it).
float shadowfitCompare(vec3 uv, float reference, vec3 wsBiased, vec3 wsNormal, float texelSize, vec3 fitted, float distance) {
#if SHADOWFIT_FILTER_EVSM
  return shadowfitEvsmShadow(shadowfitShadowMoments, uv, reference, shadowfitLight.evsmBleed);
#elif SHADOWFIT_FILTER_PCSS
  vec2 gradient = shadowfitReceiverDepthGradient(wsBiased, wsNormal, texelSize, fitted, int(uv.z));
  return shadowfitPcssShadow(shadowfitShadowMapDepth, shadowfitShadowMapLinear, uv, reference, gradient, wsBiased, distance);
#elif SHADOWFIT_FILTER_SIZE == 0
  vec2 size = vec2(textureSize(shadowfitShadowMap, 0).xy);
  vec2 halfTexel = 0.5 / size;  // the nearest texel inside the layer
  vec2 at = clamp(uv.xy, halfTexel, 1.0 - halfTexel);
  if (shadowfitReceiverPlaneBias()) {  // Dou et al. 2014: the receiver's plane at the texel's centre
    vec2 t = at * size - 0.5;
    reference += dot(shadowfitReceiverDepthGradient(wsBiased, wsNormal, texelSize, fitted, int(uv.z)), floor(t + 0.5) - t);
  }
  return texture(shadowfitShadowMap, vec4(at, uv.z, reference));
#else
  vec2 gradient = shadowfitReceiverDepthGradient(wsBiased, wsNormal, texelSize, fitted, int(uv.z));
#if SHADOWFIT_FILTER_CASTANO
  return shadowfitCastanoShadow(shadowfitShadowMapLinear, uv, reference, gradient, SHADOWFIT_FILTER_SIZE);
#else
  return shadowfitFilteredShadow(shadowfitShadowMapDepth, uv, reference, gradient, SHADOWFIT_FILTER_SIZE,
                                 SHADOWFIT_FILTER_GAUSSIAN != 0);
#endif
#endif
}

// The shadow factor in layer `layer` of the set (which holds the receiver).
float shadowfitVisibilityInLayer(vec3 wsPosition, vec3 wsNormal, vec3 wsToLight, float NdotL, float distance, int layer) {
  float texel = shadowfitTexelSizeAt(wsPosition, distance, layer);
  vec3 wsBiased = shadowfitBiasedPosition(wsPosition, wsNormal, wsToLight, NdotL, texel);
  ShadowfitBaseLight b = shadowfitBaseLightForLayer(wsBiased, layer);
  if (!b.inFront) return 1.0;
  vec3 fitted = shadowfitFittedCoords(b.coords, layer);
  if (fitted.z > 1.0) return 1.0;
  // With a tight depth range the bias can carry a receiver in front of the near plane, where
  // only casters pancaked to depth 0 live (thesis §3.4): compare from just behind it, so they
  // still shadow and the receiver's own depth still lights it.
  return shadowfitCompare(vec3(fitted.xy * 0.5 + 0.5, float(layer)), max(fitted.z, 1e-6), wsBiased, wsNormal, texel, fitted,
                          b.distance);
}

// The shadow factor: 1 lit, 0 shadowed, between for filtered edges. `servingLayer` is an output:
// the layer that answered (chosen at the unbiased position; the bias moves a receiver by about a
// texel, inside the footprint the choice kept; for a point light one of its cube face's), -1
// where none did: receivers outside every layer count as lit, or ask S' with
// OutsideFit::CoarseMap. With a blend band (LightFitSettings::layerBlend), receivers near their
// layer's edge mix in the next finest layer that holds them. `wsNormal` and `wsToLight` are unit
// vectors, NdotL their dot product. N.L <= 0: the receiver faces away from the light and its
// direct light is 0 whatever the map says; the slope bias is then at its cap (tan theta = 10) and
// the factor means nothing, so skip the call there (as examples/engine/shaders/shade.frag does) or
// multiply by max(N.L, 0).
float shadowfitVisibility(vec3 wsPosition, vec3 wsNormal, vec3 wsToLight, float NdotL, out int servingLayer) {
  ShadowfitBaseLight unbiased = shadowfitBaseLight(wsPosition);
  vec3 fitted;
  // A point light's receiver is served by the layers of the face that holds it: the faces'
  // frusta overlap by more than a footprint, so a lookup next to a seam reads only its own face.
  servingLayer = unbiased.inFront ? shadowfitChooseLayer(unbiased.coords, unbiased.face, kShadowfitFootprintTexels, fitted) : -1;
  float distance = unbiased.distance;
  if (servingLayer >= 0) {
    float visibility = shadowfitVisibilityInLayer(wsPosition, wsNormal, wsToLight, NdotL, distance, servingLayer);
    float edge = shadowfitLayerEdgeWeight(fitted, kShadowfitFootprintTexels, shadowfitLight.layerBlend);
    if (edge > 0.0) {
      vec3 nextFitted;
      int next = shadowfitChooseLayerExcept(unbiased.coords, unbiased.face, kShadowfitFootprintTexels, servingLayer, nextFitted);
      if (next >= 0)
        visibility = mix(visibility, shadowfitVisibilityInLayer(wsPosition, wsNormal, wsToLight, NdotL, distance, next), edge);
    }
    return visibility;
  }
  if (!unbiased.inFront) return 1.0;
#ifndef SHADOWFIT_OUTSIDE_COARSE_MAP
  return 1.0;
#else
  float coarseTexel = shadowfitCoarseTexelSize(distance, 0);
  vec3 coarse = shadowfitBaseLight(shadowfitBiasedPosition(wsPosition, wsNormal, wsToLight, NdotL, coarseTexel)).coords;
  if (any(greaterThan(abs(coarse.xy), vec2(1.0))) || coarse.z > 1.0) return 1.0;
  return texture(shadowfitCoarseMap, vec3(coarse.xy * 0.5 + 0.5, coarse.z));  // S': point-sampled
#endif
}
#endif
