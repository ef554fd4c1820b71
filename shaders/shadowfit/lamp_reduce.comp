#version 450 core
// The lamps' one reduction (fit-atlas, src/lamps/lamp_reduction.cpp): over the camera depth, for
// every lamp and cube face, the box of the visible pixels it reaches in that face's coordinates,
// their count, and a histogram of their demand: the slot side at which a pixel's footprint in the
// face is one texel (2 / sqrt(|det J|), J = d(face coordinates) / d(pixels)). A 16x16 tile first
// lists the lamps whose reach meets its pixels' box, so each pixel is tested only against those:
// the cost follows the pixels and the lamps that reach them, not pixels x lamps. With
// KEEP_SHADOWED (fit-atlas +shadowed) a pixel counts for a face only where the coarse S' atlas
// does not say it is clearly lit (thesis §3.2).
layout(local_size_x = 16, local_size_y = 16) in;

#include "shadowfit/bindings.glsl"
#ifdef KEEP_SHADOWED
// fit-atlas +shadowed: the lamp records and the map lamps.glsl reads are the coarse S' atlas's
// (every face whole, src/lamps/lamp_coarse.cpp), bound in the slots' and the map's place for this dispatch.
#define LAMP_SLOTS_BINDING SHADOWFIT_LAMP_COARSE_SLOT_BINDING
#endif
#include "shadowfit/lamps.glsl"
#define LAMP_FACES_ACCESS  // written here
#include "shadowfit/lamp_faces.glsl"

layout(binding = SHADOWFIT_INPUT_UNIT) uniform sampler2D cameraDepth;      // DEPTH_COMPONENT32F, read by texelFetch
layout(location = SHADOWFIT_LOC_LAMP_WORLD_FROM_CLIP) uniform mat4 worldFromClip;          // the camera's inverse
layout(location = SHADOWFIT_LOC_LAMP_IMAGE_SIZE) uniform ivec2 imageSize_;
layout(location = SHADOWFIT_LOC_LAMP_EYE) uniform vec3 wsEye;
layout(location = SHADOWFIT_LOC_LAMP_ONLY) uniform int onlyLamp;  // -1: every lamp (the one reduction); k: lamp k alone (+split)
shared uint tileMin[3], tileMax[3];
shared uint tileLamps[SHADOWFIT_MAX_SHADOWED_LAMPS];
shared uint tileLampCount;

// The world position at pixel p, or w = 0 for sky and outside the image.
vec4 worldAt(ivec2 p) {
  if (any(lessThan(p, ivec2(0))) || any(greaterThanEqual(p, imageSize_))) return vec4(0.0);
  float depth = texelFetch(cameraDepth, p, 0).r;
  if (depth >= 1.0) return vec4(0.0);
  vec2 ndc = (vec2(p) + 0.5) / vec2(imageSize_) * 2.0 - 1.0;
  vec4 w = worldFromClip * vec4(ndc, depth, 1.0);
  return vec4(w.xyz / w.w, 1.0);
}

// A neighbour on the same surface: within a tenth of the pixel's distance from the eye (ground
// seen at a grazing angle spreads its pixels far apart; a silhouette jumps further).
bool sameSurface(vec4 n, vec3 p, vec3 eye) { return n.w > 0.0 && distance(n.xyz, p) < 0.1 * distance(p, eye) + 1e-4; }

#ifdef KEEP_SHADOWED
// The coarse atlas's 2x2 hardware comparison at `ndc` moved by `shift` texels, clamped half a
// texel inside the cell: 1 lit, 0 shadowed.
float coarseCompare(LampSlotView view, vec3 ndc, vec2 shift) {
  float inset = 0.5 / view.params.z;
  vec2 uv = clamp(ndc.xy * 0.5 + 0.5 + shift / view.params.z, vec2(inset), vec2(1.0 - inset));
  return texture(lampShadowMap, vec4(view.rect.xy + uv * view.rect.zw, view.params.x, clamp(ndc.z, 0.0, 1.0)));
}

// Thesis §3.2's keep test against S': false when the coarse map says p is clearly lit, its 2x2
// comparison lit at p and one and a half coarse texels to each side (what S' misses by its
// coarseness stays kept). The receiver moves as lampVisibility moves it (lampBiasedLookup, in
// the coarse texel).
bool mayBeShadowed(int k, int face, vec3 p, vec3 N) {
  LampSlotView view = lampSlots[6 * k + face];
  vec3 toLight = normalize(lamps[k].positionReach.xyz - p);
  float NdotL = clamp(dot(N, toLight), 0.0, 1.0);
  vec3 q, ndc;
  float texel;
  if (!lampBiasedLookup(view, p, N, toLight, NdotL, q, ndc, texel)) return true;
  const vec2 taps[5] = vec2[5](vec2(0.0), vec2(1.0, 0.0), vec2(-1.0, 0.0), vec2(0.0, 1.0), vec2(0.0, -1.0));
  for (int t = 0; t < 5; ++t)
    if (coarseCompare(view, ndc, 1.5 * taps[t]) < 1.0) return true;
  return false;
}
#endif

vec2 faceCoords(int view, vec3 p) {
  vec4 clip = lampFaceViews[view] * vec4(p, 1.0);
  return clip.xy / clip.w;
}

void main() {
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  uint local = gl_LocalInvocationIndex;
  if (local == 0u) {
    for (int a = 0; a < 3; ++a) {
      tileMin[a] = 0xFFFFFFFFu;
      tileMax[a] = 0u;
    }
    tileLampCount = 0u;
  }
  barrier();
  vec4 p = worldAt(pixel);
  if (p.w > 0.0)
    for (int a = 0; a < 3; ++a) {
      atomicMin(tileMin[a], shadowfitOrderedBits(p[a]));
      atomicMax(tileMax[a], shadowfitOrderedBits(p[a]));
    }
  barrier();
  // The lamps whose reach sphere meets the tile's box.
  if (local < uint(lampCount.x) && tileMin[0] <= tileMax[0] && (onlyLamp < 0 || int(local) == onlyLamp)) {
    vec3 lo = vec3(shadowfitFloatFromOrderedBits(tileMin[0]), shadowfitFloatFromOrderedBits(tileMin[1]), shadowfitFloatFromOrderedBits(tileMin[2]));
    vec3 hi = vec3(shadowfitFloatFromOrderedBits(tileMax[0]), shadowfitFloatFromOrderedBits(tileMax[1]), shadowfitFloatFromOrderedBits(tileMax[2]));
    vec3 c = lamps[local].positionReach.xyz;
    vec3 d = clamp(c, lo, hi) - c;
    float r = lamps[local].positionReach.w;
    if (dot(d, d) <= r * r) tileLamps[atomicAdd(tileLampCount, 1u)] = local;
  }
  barrier();
  if (p.w == 0.0) return;
  vec3 eye = wsEye;
  // The neighbours that differentiate the face coordinates: right / up, else left / down.
  vec4 nx = worldAt(pixel + ivec2(1, 0)), ny = worldAt(pixel + ivec2(0, 1));
  float sx = 1.0, sy = 1.0;
  if (!sameSurface(nx, p.xyz, eye)) { nx = worldAt(pixel - ivec2(1, 0)); sx = -1.0; }
  if (!sameSurface(ny, p.xyz, eye)) { ny = worldAt(pixel - ivec2(0, 1)); sy = -1.0; }
  bool differentiable = sameSurface(nx, p.xyz, eye) && sameSurface(ny, p.xyz, eye);
#ifdef KEEP_SHADOWED
  // The surface's normal from the neighbours (facing the eye), else towards the eye.
  vec3 normal = normalize(eye - p.xyz);
  if (differentiable) {
    vec3 n = cross((nx.xyz - p.xyz) * sx, (ny.xyz - p.xyz) * sy);
    if (dot(n, n) > 0.0) normal = normalize(n) * (dot(n, eye - p.xyz) < 0.0 ? -1.0 : 1.0);
  }
#endif
  for (uint t = 0u; t < tileLampCount; ++t) {
    int k = int(tileLamps[t]);
    vec3 toPixel = p.xyz - lamps[k].positionReach.xyz;
    float distance = length(toPixel);
    if (distance >= lamps[k].positionReach.w) continue;
    int face = 0;
    if (lamps[k].directionKind.w > 1.5) face = lampCubeFace(toPixel);
    else if (dot(toPixel / max(distance, 1e-6), lamps[k].directionKind.xyz) <= lamps[k].cosines.y) continue;  // outside the cone
    int view = 6 * k + face;
    vec2 c = faceCoords(view, p.xyz);
    if (any(greaterThan(abs(c), vec2(1.0)))) continue;  // a spot's cone corner past its frustum
#ifdef KEEP_SHADOWED
    if (!mayBeShadowed(k, face, p.xyz, normal)) continue;
#endif
    atomicMin(faceBounds[view].minBits[0], shadowfitOrderedBits(c.x));
    atomicMin(faceBounds[view].minBits[1], shadowfitOrderedBits(c.y));
    atomicMax(faceBounds[view].maxBits[0], shadowfitOrderedBits(c.x));
    atomicMax(faceBounds[view].maxBits[1], shadowfitOrderedBits(c.y));
    atomicAdd(faceBounds[view].count, 1u);
    if (!differentiable) continue;
    vec2 dx = (faceCoords(view, nx.xyz) - c) * sx, dy = (faceCoords(view, ny.xyz) - c) * sy;
    float area = abs(dx.x * dy.y - dx.y * dy.x);
    if (area <= 0.0) continue;
    float side = 2.0 / sqrt(area);
    int bin = clamp(int(floor(2.0 * (log2(side) - 4.0))), 0, LAMP_DEMAND_BINS - 1);
    atomicAdd(faceBounds[view].demanded, 1u);
    atomicAdd(faceBounds[view].demand[bin], 1u);
  }
}
