// The lamps (ShadowAtlas, include/shadowfit/shadow_atlas.hpp; the testbed's Scene::lights' spot
// and point lights): how each lights a surface point, and its shadow test in the slot its view
// holds (per-light maps or the shared atlas). Written by src/lamps/lamp_shadows.cpp (LampGpu
// mirrors Lamp, std430). An engine calls shadowfitLampShadow() and lights the lamps its own way.
#include "shadowfit/lamp_slots.glsl"

struct Lamp {
  vec4 positionReach;  // xyz world position, w the reach (its range, or the scene's extent for range 0)
  vec4 directionKind;  // xyz the spot's direction, w 1 spot, 2 point
  vec4 radiance;       // rgb colour times intensity
  vec4 cosines;        // x cos(inner half-angle), y cos(outer half-angle), z tan of a face's half-angle
  ivec4 faceSlotsA;    // the slot record of faces 0..3 (a spot: x), -1 for none (unshadowed there)
  ivec4 faceSlotsB;    // faces 4 and 5
};
layout(std430, binding = SHADOWFIT_LAMP_BINDING) readonly buffer Lamps {
  ivec4 lampCount;  // x
  Lamp lamps[];
};
layout(binding = SHADOWFIT_LAMP_MAP_UNIT) uniform sampler2DArrayShadow lampShadowMap;  // GL_LINEAR comparison: 2x2 PCF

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

// Where the receiver at p looks its slot `view` up, in the view's NDC: moved along its normal by
// half a texel plus 1.5 texels times sin(angle to the light), the texel being the slot's at that
// depth (the caster pass adds a slope-scaled polygon offset); false behind the view.
bool lampLookupAt(LampSlotView view, vec3 p, vec3 N, float NdotL, out vec3 ndc) {
  float texel = view.params.y * max((view.clipFromWorld * vec4(p, 1.0)).w, 0.0);
  vec3 q = p + N * texel * (0.5 + 1.5 * sqrt(max(1.0 - NdotL * NdotL, 0.0)));
  vec4 clip = view.clipFromWorld * vec4(q, 1.0);
  ndc = clip.xyz / clip.w;
  return clip.w > 0.0;
}

// The 2x2 comparison at `ndc` moved by `shift` texels, clamped half a texel inside the slot so
// that the footprint never reads a neighbour's texels: 1 lit, 0 shadowed.
float lampCompare(LampSlotView view, vec3 ndc, vec2 shift) {
  float inset = 0.5 / view.params.z;
  vec2 uv = clamp(ndc.xy * 0.5 + 0.5 + shift / view.params.z, vec2(inset), vec2(1.0 - inset));
  return texture(lampShadowMap, vec4(view.rect.xy + uv * view.rect.zw, view.params.x, clamp(ndc.z, 0.0, 1.0)));
}

// 1 lit, 0 shadowed (2x2 PCF in between); 1 for a lamp without a slot.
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
  vec3 ndc;
  if (!lampLookupAt(view, p, N, NdotL, ndc)) return 1.0;
  return lampCompare(view, ndc, vec2(0.0));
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
