// Percentage-closer soft shadows (Fernando 2005) sized in world units: a blocker search over the
// region of the map from which a caster could hide part of the light from the receiver, the
// penumbra that the mean blocker's distance gives under the light's size (similar triangles),
// and a PCF of that radius. The light's size is LightTransform::lightSize (the sun's tan of half
// its angular diameter, a local light's radius in metres); every length is turned into texels by
// the layer's texel size along each axis at the depth in question (shadowfitTexelSizeAxes; a
// warped map's blocker is placed in the world through the warp), so the search and the
// penumbra cover the same world region whatever the map's resolution or crop: a fitted map spends
// more texels on the same penumbra, not a narrower one. Taps are a Vogel (golden-angle) disc,
// turned per receiver by interleaved gradient noise over the map's quarter-texels: no banding,
// a fine noise the eye and the camera's motion average away. Taps past the layer's edge carry no
// weight (as filters.glsl's), but under fit-shadowed read as lit (below). Samplers: raw depth for the search, linear comparison for the PCF.
#ifndef SHADOWFIT_PCSS_GLSL
#define SHADOWFIT_PCSS_GLSL
#include "shadowfit/light_space.glsl"

const int kShadowfitPcssSearchTaps = 16;
const int kShadowfitPcssFilterTaps = 32;
// The widest search and penumbra, in texels of radius: a larger light, a deeper gap or a finer
// fitted map spreads the same taps over more texels (each a bilinear comparison), never farther
// than this. A fitted crop's texels can be a millimetre, and a few centimetres of penumbra then
// span a hundred of them (a cap of 32 narrowed the test plate's penumbra under fit-shadowed to 0.9).
const float kShadowfitPcssMaxRadiusTexels = 128.0;
// A tap past the layer's edge carries no weight, but under fit-shadowed (SHADOWFIT_KEEP_PENUMBRA)
// with one layer (a face's, for a point light) it counts as lit: the crop bounds the kept pixels,
// penumbrae included, and what lies past it is lit by the keep test's own account (with K
// layers an edge may lie inside the shadow, where the next layer goes on: measured worse, 0.00079
// against 0.00076 on the path); without weight there the lit side of a penumbra at the
// crop's edge lost its lit taps and came out too dark (the spot test's plate: penumbra MAE 0.033,
// against the scene fit's 0.016).
#ifdef SHADOWFIT_KEEP_PENUMBRA
const bool kShadowfitPcssPastTheLayerIsLit = true;
#else
const bool kShadowfitPcssPastTheLayerIsLit = false;
#endif

// Tap `i` of `count` on the unit disc, turned by `angle`.
vec2 shadowfitVogelTap(int i, int count, float angle) {
  float r = sqrt((float(i) + 0.5) / float(count));
  float theta = float(i) * 2.39996323 + angle;
  return r * vec2(cos(theta), sin(theta));
}

// Jimenez's interleaved gradient noise in [0, 1).
float shadowfitInterleavedGradientNoise(vec2 cell) {
  return fract(52.9829189 * fract(dot(cell, vec2(0.06711056, 0.00583715))));
}

// The radius, in world units across the light, of the cone from a receiver at light distance
// `receiverDistance` to the light's disc, at light distance `distance` (0 at the receiver).
float shadowfitLightConeRadius(float receiverDistance, float distance) {
  float gap = max(receiverDistance - distance, 0.0);
  if (!shadowfitPerspective()) return gap * shadowfitLight.lightSize;  // the sun: a cone of tan(half angle)
  return shadowfitLight.lightSize * gap / max(receiverDistance, 1e-6);
}

// World size of one texel of layer `layer` at light distance `distance`, along the map's x and y:
// a crop that is longer than wide (a shadow's strip) has texels of two sizes, and a penumbra
// measured in the larger would be too narrow along the other. From the scene fit's projection
// (orthographic: 2 / P[i][i] world units across; perspective: 2 d / P[i][i]), the face's crop
// and the layer's; a warped map's (lispsm) is shadowfitTexelSizeAt's, the same along both.
vec2 shadowfitTexelSizeAxes(vec3 wsPosition, float distance, int layer) {
  if (shadowfitWarped()) return vec2(shadowfitTexelSizeAt(wsPosition, distance, layer));
  mat4 P = shadowfitLight.lightClipFromView;
  int face = shadowfitFaceOfLayer(layer);
  vec2 faceScale = shadowfitIsCube() ? shadowfitLight.faceCrops[face].xy : vec2(1.0);
  vec2 ndcPerWorld = vec2(P[0][0], P[1][1]) * faceScale * shadowfitLight.layers[layer].cropScale.xy;
  float across = shadowfitPerspective() ? max(distance, 0.0) : 1.0;
  return 2.0 * across / (abs(ndcPerWorld) * shadowfitLight.layerResolution);
}

// The light distance of fitted depth `fittedDepth` in layer `layer`.
float shadowfitDistanceOfFittedDepth(float fittedDepth, int layer) {
  float scale = shadowfitLight.layers[layer].cropScale.z, bias = shadowfitLight.layers[layer].cropBias.z;
  return shadowfitDistanceFromDepth((fittedDepth - bias) / max(scale, 1e-12));
}

// A warped map's (lispsm, the fit inside the warp: the sun's) depth is not a light distance: the
// world point at fitted coordinates `fitted` of layer `layer`, undoing the crop, the warp's
// projection and its view (`worldFromBaseClip`: the inverse of the scene fit's clip from world,
// taken once per lookup). On the light's ray through a receiver's texel, its distance from the
// receiver is the gap a caster there leaves.
vec3 shadowfitWorldOfFitted(vec3 fitted, int layer, mat4 worldFromBaseClip) {
  vec3 base = (fitted - shadowfitLight.layers[layer].cropBias) / shadowfitLight.layers[layer].cropScale;
  vec4 world = worldFromBaseClip * vec4(base, 1.0);
  return world.xyz / world.w;
}

// The search's radius in texels: where a caster between the layer's near plane and the receiver
// can stand, the widest reach of the cone (at the near plane for a local light, whose texels
// shrink toward it).
vec2 shadowfitPcssSearchTexels(vec2 fittedXy, vec3 wsPosition, float receiverDistance, int layer, mat4 worldFromBaseClip) {
  if (shadowfitWarped()) {
    float gap = distance(wsPosition, shadowfitWorldOfFitted(vec3(fittedXy, 0.0), layer, worldFromBaseClip));
    return shadowfitLight.lightSize * gap / max(shadowfitTexelSizeAxes(wsPosition, receiverDistance, layer), 1e-12);
  }
  float near = shadowfitDistanceOfFittedDepth(0.0, layer);
  return shadowfitLightConeRadius(receiverDistance, near) / max(shadowfitTexelSizeAxes(wsPosition, near, layer), 1e-12);
}

// The penumbra's radius in world units at the receiver: the cone's radius at the mean blocker,
// seen from the receiver (sun: (dR - dB) tan; local: r (dR - dB) / dB).
float shadowfitPcssPenumbra(vec2 fittedXy, float blockerDepth, vec3 wsPosition, float receiverDistance, int layer,
                            mat4 worldFromBaseClip) {
  if (shadowfitWarped())
    return shadowfitLight.lightSize *
           distance(wsPosition, shadowfitWorldOfFitted(vec3(fittedXy, blockerDepth), layer, worldFromBaseClip));
  float blockerDistance = shadowfitDistanceOfFittedDepth(blockerDepth, layer);
  float gap = max(receiverDistance - blockerDistance, 0.0);
  return shadowfitPerspective() ? shadowfitLight.lightSize * gap / max(blockerDistance, 1e-6) : shadowfitLight.lightSize * gap;
}

// The soft shadow factor at uv (u, v, layer) for a receiver at `wsPosition`, light distance
// `receiverDistance`, whose fitted depth is `reference`, comparing along the receiver plane
// `depthPerTexel`.
float shadowfitPcssShadow(sampler2DArray depthMap, sampler2DArrayShadow linearMap, vec3 uv, float reference,
                          vec2 depthPerTexel, vec3 wsPosition, float receiverDistance) {
  int layer = int(uv.z);
  vec2 size = vec2(textureSize(depthMap, 0).xy);
  vec2 at = uv.xy * size;  // in texels
  float angle = 6.2831853 * shadowfitInterleavedGradientNoise(floor(at * 4.0));
  vec2 fittedXy = uv.xy * 2.0 - 1.0;
  mat4 worldFromBaseClip = shadowfitWarped() ? inverse(shadowfitLight.lightClipFromView * shadowfitLight.lightViewFromWorld) : mat4(1.0);
  vec2 searchTexels = clamp(shadowfitPcssSearchTexels(fittedXy, wsPosition, receiverDistance, layer, worldFromBaseClip), 1.0,
                            kShadowfitPcssMaxRadiusTexels);
  float blockerSum = 0.0, blockers = 0.0;
  for (int i = 0; i < kShadowfitPcssSearchTaps; ++i) {
    vec2 offset = shadowfitVogelTap(i, kShadowfitPcssSearchTaps, angle) * searchTexels;
    ivec2 texel = ivec2(floor(at + offset));
    if (any(lessThan(texel, ivec2(0))) || any(greaterThanEqual(texel, ivec2(size)))) continue;
    float stored = texelFetch(depthMap, ivec3(texel, layer), 0).r;
    if (stored < reference + dot(depthPerTexel, vec2(texel) + 0.5 - at)) {
      blockerSum += stored;
      blockers += 1.0;
    }
  }
  if (blockers == 0.0) return 1.0;
  float penumbra = shadowfitPcssPenumbra(fittedXy, blockerSum / blockers, wsPosition, receiverDistance, layer, worldFromBaseClip);
  vec2 radius = penumbra / max(shadowfitTexelSizeAxes(wsPosition, receiverDistance, layer), 1e-12);
  radius = clamp(radius, 1.0, kShadowfitPcssMaxRadiusTexels);
  float blocked = 0.0, total = 0.0;
  for (int i = 0; i < kShadowfitPcssFilterTaps; ++i) {
    vec2 tap = at + shadowfitVogelTap(i, kShadowfitPcssFilterTaps, angle) * radius;
    if (any(lessThan(tap, vec2(0.5))) || any(greaterThan(tap, size - 0.5))) {  // its bilinear reads past the layer
      total += kShadowfitPcssPastTheLayerIsLit && shadowfitLayersPerFace() == 1 ? 1.0 : 0.0;
      continue;
    }
    float tapReference = reference + dot(depthPerTexel, tap - at);
    blocked += 1.0 - texture(linearMap, vec4(tap / size, uv.z, tapReference));
    total += 1.0;
  }
  return total > 0.0 ? 1.0 - blocked / total : 1.0;
}
#endif
