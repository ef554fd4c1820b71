// The lamps (ShadowAtlas, include/shadowfit/shadow_atlas.hpp; the testbed's Scene::lights' spot
// and point lights): how each lights a surface point, and its shadow test in the slot its view
// holds (per-light maps or the shared atlas). Written by src/lamps/lamp_shadows.cpp (LampGpu
// mirrors Lamp, std430). An engine calls shadowfitLampShadow() and lights the lamps its own way.
#include "shadowfit/lamp_slots.glsl"
#include "shadowfit/filters.glsl"

struct Lamp {
  vec4 positionReach;  // xyz world position, w the reach (its range, or the scene's extent for range 0)
  vec4 directionKind;  // xyz the spot's direction, w 1 spot, 2 point
  vec4 radiance;       // rgb colour times intensity
  vec4 cosines;        // x cos(inner half-angle), y cos(outer half-angle), z tan of a face's half-angle
  ivec4 faceSlotsA;    // the slot record of faces 0..3 (a spot: x), -1 for none (unshadowed there)
  ivec4 faceSlotsB;    // faces 4 and 5
};
layout(std430, binding = SHADOWFIT_LAMP_BINDING) readonly buffer Lamps {
  ivec4 lampCount;  // x the lamps; the lookup's ShadowFilter: y its size (0 point, 1 bilinear, 3..9), z 0 box, 1 Gaussian, 2 Castano
  vec4 lampBias;    // the lookup's ShadowBias, in the slot's texels: x constant, y slope, z normal offset
  Lamp lamps[];
};
layout(binding = SHADOWFIT_LAMP_MAP_UNIT) uniform sampler2DArrayShadow lampShadowMap;  // GL_LINEAR comparison (Castano's taps)
layout(binding = SHADOWFIT_LAMP_DEPTH_UNIT) uniform sampler2DArray lampShadowDepth;    // raw, nearest (the filters)

struct LampSample {
  vec3 wsToLight;
  float NdotL;    // clamped to [0, 1]
  float falloff;  // the spot's cone times KHR_lights_punctual's range window over distance squared
  bool receiver;  // within reach, facing it, inside the cone: a pixel its shadow can darken
};

LampSample sampleLamp(int k, vec3 p, vec3 N) {
  LampSample s;
  vec3 d = lamps[k].positionReach.xyz - p;
  float distance = length(d);
  s.wsToLight = d / max(distance, 1e-6);
  s.NdotL = max(dot(N, s.wsToLight), 0.0);
  float cone = 1.0;
  if (lamps[k].directionKind.w < 1.5)
    cone = smoothstep(lamps[k].cosines.y, lamps[k].cosines.x, dot(-s.wsToLight, lamps[k].directionKind.xyz));
  float x = distance / lamps[k].positionReach.w;
  float window = clamp(1.0 - x * x * x * x, 0.0, 1.0);
  s.falloff = cone * window * window / max(distance * distance, 0.01);
  s.receiver = x < 1.0 && s.NdotL > 0.0 && cone > 0.0;
  return s;
}

// The cube face of light-centred direction d (cubeFaceOf in include/shadowfit/light_fit.hpp).
int lampCubeFace(vec3 d) {
  vec3 a = abs(d);
  int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  return 2 * axis + (d[axis] < 0.0 ? 1 : 0);
}

// The receiver moved to where it is compared (shadowfitBiasedPosition's rule, lookup.glsl): along
// its normal by normalOffset * (1 - N.L) texels, then toward the lamp by constant + slope *
// tan(theta) texels, the texel being the slot's at the receiver's depth.
vec3 lampBiasedPosition(vec3 p, vec3 N, vec3 toLight, float NdotL, float texel) {
  float tanTheta = min(sqrt(max(1.0 - NdotL * NdotL, 0.0)) / max(NdotL, 1e-3), 10.0);
  return p + N * (texel * lampBias.z * (1.0 - NdotL)) + toLight * (texel * (lampBias.x + lampBias.y * tanTheta));
}

// The biased receiver q (lampBiasedPosition, in the slot's texel at p's depth `texel`) and its
// NDC in the slot's view; false behind the view.
bool lampBiasedLookup(LampSlotView view, vec3 p, vec3 N, vec3 toLight, float NdotL, out vec3 q, out vec3 ndc, out float texel) {
  texel = view.params.y * max((view.clipFromWorld * vec4(p, 1.0)).w, 0.0);
  q = lampBiasedPosition(p, N, toLight, NdotL, texel);
  vec4 clip = view.clipFromWorld * vec4(q, 1.0);
  ndc = clip.xyz / max(clip.w, 1e-30);
  return clip.w > 0.0;
}

// The slot's comparison at `ndc` (the biased receiver q's, in the slot's view) under the lamps'
// ShadowFilter, over the slot's texels only (the filters of filters.glsl, along the receiver's
// plane): 1 lit, 0 shadowed.
float lampCompare(LampSlotView view, vec3 ndc, vec3 q, vec3 N, float texel) {
  vec2 size = vec2(textureSize(lampShadowDepth, 0).xy);
  vec4 rect = vec4(view.rect.xy * size, (view.rect.xy + view.rect.zw) * size);
  vec3 uv = vec3(view.rect.xy + (ndc.xy * 0.5 + 0.5) * view.rect.zw, view.params.x);
  float reference = clamp(ndc.z, 0.0, 1.0);
  if (lampCount.y == 0) {  // point: the nearest texel inside the slot
    ivec2 t = ivec2(clamp(floor(uv.xy * size), rect.xy, rect.zw - 1.0));
    return reference <= texelFetch(lampShadowDepth, ivec3(t, int(uv.z)), 0).r ? 1.0 : 0.0;
  }
  vec3 t1 = normalize(cross(N, abs(N.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
  vec3 t2 = cross(N, t1);
  vec4 c1 = view.clipFromWorld * vec4(q + t1 * texel, 1.0), c2 = view.clipFromWorld * vec4(q + t2 * texel, 1.0);
  vec2 gradient = c1.w > 0.0 && c2.w > 0.0 ? shadowfitDepthPerTexel(c1.xyz / c1.w - ndc, c2.xyz / c2.w - ndc, 0.5 * view.params.z)
                                           : vec2(0.0);
  if (lampCount.z == 2) return shadowfitCastanoShadowIn(lampShadowMap, uv, rect, reference, gradient, lampCount.y);
  return shadowfitFilteredShadowIn(lampShadowDepth, uv, rect, reference, gradient, lampCount.y, lampCount.z == 1);
}

// 1 lit, 0 shadowed (filtered in between); 1 for a lamp without a slot.
float lampVisibility(int k, vec3 p, vec3 N, float NdotL) {
  int face = lamps[k].directionKind.w > 1.5 ? lampCubeFace(p - lamps[k].positionReach.xyz) : 0;
  int slot = face < 4 ? lamps[k].faceSlotsA[face] : lamps[k].faceSlotsB[face - 4];
  if (slot < 0) return 1.0;
  LampSlotView view = lampSlots[slot];
  if (view.params.z <= 0.0) return 1.0;  // fit-atlas gave the face no slot: it saw no kept pixel
  // Outside the slot's view: lit (fit-atlas +shadowed crops to the receivers of shadow S' found;
  // every other receiver of a face lies inside its view).
  vec4 at = view.clipFromWorld * vec4(p, 1.0);
  if (at.w <= 0.0 || any(greaterThan(abs(at.xy), vec2(at.w)))) return 1.0;
  vec3 q, ndc;
  float texel;
  if (!lampBiasedLookup(view, p, N, normalize(lamps[k].positionReach.xyz - p), NdotL, q, ndc, texel)) return 1.0;
  return lampCompare(view, ndc, q, N, texel);
}

// The engine's lookup: 1 lit, 0 shadowed for the lamp at `lamp` (ShadowAtlas::shaderIndex; -1, a
// lamp not shadowed this frame, is lit) at world point p with unit normal N.
float shadowfitLampShadow(int lamp, vec3 p, vec3 N) {
  if (lamp < 0 || lamp >= lampCount.x) return 1.0;
  vec3 toLight = normalize(lamps[lamp].positionReach.xyz - p);
  return lampVisibility(lamp, p, N, max(dot(N, toLight), 0.0));
}

// Every lamp's light at p (a loop over all of them: see docs/design/lamps.md on clustered lists).
vec3 lampsRadiance(vec3 p, vec3 N) {
  vec3 sum = vec3(0.0);
  for (int k = 0; k < lampCount.x; ++k) {
    LampSample s = sampleLamp(k, p, N);
    if (!s.receiver) continue;
    sum += lamps[k].radiance.rgb * (s.NdotL * s.falloff * lampVisibility(k, p, N, s.NdotL));
  }
  return sum;
}
