#version 450 core
// Tessellation factors of a smooth character's patch, from its 16 geometry points.
//   tessLevel > 0: that many segments on every edge and inside.
//   tessLevel = 0 ("pixel"): factors that keep the triangles within tessTolerance pixels of the
//     patch in the pass's own target: camera pixels, or the layer's fitted shadow-map texels (the
//     crop T the fit pass left in the light buffer: fit and tessellation agree without a
//     read-back). The distance is bounded in world space, so it holds in depth as well as across
//     the image (a shadow pass's depth error is what its bias must cover), against the world size
//     of one target pixel at the nearest control point (the patch lies in their convex hull):
//     an edge's cubic C, |C''| <= M, cut into N equal steps strays at most M / (8 N^2) from its
//     chords, and for a cubic Bezier M = 6 max |b0 + b2 - 2 b1|, |b1 + b3 - 2 b2| (its second
//     derivative's control points). Inside, the bound of Filip, Magedson and Markot ("Surface
//     algorithms using bounds on derivatives", CAGD 3(4), 1986) on the linear interpolant of a
//     uniform triangulation: (Muu / Nu^2 + 2 Muv / (Nu Nv) + Mvv / Nv^2) / 8, which
//     Nu = sqrt((Muu + Muv) / (4 tol)), Nv = sqrt((Mvv + Muv) / (4 tol)) keep below tol. A patch
//     reaching behind the eye (or a spot light) takes the largest factor.
// Camera passes also pass on the bound for the factors chosen (surfaceLift, world units): the
// evaluation stage lifts the shaded point by it along the normal, onto the side of its chord where
// the patch lies. Without it a receiver's chord, inside the curved surface by up to that much, falls
// behind the finer triangles a fitted shadow pass draws of the same patch: self-shadowing the bias
// (a fraction of a fitted texel) does not cover.
// Each edge's factor depends on that edge's four points alone, taken in an order-free way, so the
// two patches sharing an edge give it the same factor bit for bit (no cracks). A patch whose
// control points all lie beyond one side of the target (x or y) is not drawn: its convex hull holds
// it. Near and far are not tested (a tight light range pancakes casters).
layout(vertices = 1) out;

#include "common/smooth_patch.glsl"
#if defined(SHADOW_CASTER)
#include "shadowfit/light_space.glsl"
layout(location = 21) uniform int casterLayer;
#ifdef SHADOW_CASTER_LAYERED
flat in int vertexLayer[];
patch out int patchLayer;
#endif
#else
#ifdef LAMP_CASTER
#define LAMP_CASTER_CULL_ONLY 1  // the slot's view; the evaluation stage places it in the map
#include "shadowfit/lamp_caster.glsl"
#else
layout(location = 0) uniform mat4 clipFromWorld;
#endif
layout(location = 26) uniform float tessPixelPerDepth;  // a camera pixel's world size at view depth 1
patch out float surfaceLift;
#endif
layout(location = 24) uniform int tessLevel;        // 1..64, or 0 for the pixel bound
layout(location = 25) uniform float tessTolerance;  // target pixels (texels), the pixel bound's

const float kMaxLevel = 64.0;

#ifdef SHADOW_CASTER
int layer() {
#ifdef SHADOW_CASTER_LAYERED
  return vertexLayer[0];
#else
  return casterLayer;
#endif
}
#endif

vec4 targetClip(vec3 wsPosition) {
#ifdef SHADOW_CASTER
  float unused;
  return shadowfitCasterClip(wsPosition, layer(), unused);
#elif defined(LAMP_CASTER)
  return lampCasterClip(wsPosition);
#else
  return clipFromWorld * vec4(wsPosition, 1.0);
#endif
}

// The world size of one target pixel at clip depth w (a perspective's view distance).
float pixelSize(float w) {
#ifdef SHADOW_CASTER
  return shadowfitTexelSize(shadowfitPerspective() ? w : 0.0, layer());
#else
  return w * tessPixelPerDepth;
#endif
}

// Segments for a second-derivative bound m so that m / (8 n^2) stays within the tolerance.
float edgeLevel(float m, float tolerance) { return clamp(ceil(sqrt(m / (8.0 * tolerance))), 1.0, kMaxLevel); }
float innerLevel(float m, float tolerance) { return clamp(ceil(sqrt(m / (4.0 * tolerance))), 1.0, kMaxLevel); }

// The bound for an edge's four points a..d, the same whichever end it starts from.
float edgeBound(vec3 a, vec3 b, vec3 c, vec3 d) { return 6.0 * max(length((a + c) - 2.0 * b), length((b + d) - 2.0 * c)); }

void main() {
#ifdef SHADOW_CASTER_LAYERED
  patchLayer = vertexLayer[0];
#endif
  vec3 p[16];
  float w[16];
  bool behindEye = false;
  ivec4 outside = ivec4(0);  // points beyond -x, +x, -y, +y
  for (int k = 0; k < 16; ++k) {
    p[k] = patchPoint(patchIndex(), k);
    vec4 clip = targetClip(p[k]);
    outside += ivec4(bvec4(clip.x < -clip.w, clip.x > clip.w, clip.y < -clip.w, clip.y > clip.w));
    behindEye = behindEye || clip.w <= 1e-6;
    w[k] = clip.w;
  }
  if (any(equal(outside, ivec4(16)))) {
    gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = 0.0;
    gl_TessLevelInner[0] = gl_TessLevelInner[1] = 0.0;
    return;
  }
  // Second differences along u (rows), along v (columns), and the twist: with 6, 6 and 9 the
  // bounds on |Puu|, |Pvv| and |Puv| (their Bezier control points).
  float uu = 0.0, vv = 0.0, uv = 0.0, nearest = w[0];
  for (int r = 0; r < 4; ++r)
    for (int i = 0; i < 2; ++i) {
      uu = max(uu, length((p[i + 4 * r] + p[i + 2 + 4 * r]) - 2.0 * p[i + 1 + 4 * r]));
      vv = max(vv, length((p[r + 4 * i] + p[r + 4 * (i + 2)]) - 2.0 * p[r + 4 * (i + 1)]));
    }
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      uv = max(uv, length((p[i + 1 + 4 * (j + 1)] + p[i + 4 * j]) - (p[i + 1 + 4 * j] + p[i + 4 * (j + 1)])));
  uu *= 6.0;
  vv *= 6.0;
  uv *= 9.0;
  if (tessLevel > 0 || behindEye) {
    float n = tessLevel > 0 ? float(tessLevel) : kMaxLevel;
    gl_TessLevelOuter[0] = gl_TessLevelOuter[1] = gl_TessLevelOuter[2] = gl_TessLevelOuter[3] = n;
    gl_TessLevelInner[0] = gl_TessLevelInner[1] = n;
  } else {
    // Outer levels: [0] the u = 0 edge (column 0), [1] v = 0 (row 0), [2] u = 1, [3] v = 1; each
    // at the pixel size of its own nearest point.
    gl_TessLevelOuter[0] = edgeLevel(edgeBound(p[0], p[4], p[8], p[12]), tessTolerance * pixelSize(min(min(w[0], w[4]), min(w[8], w[12]))));
    gl_TessLevelOuter[1] = edgeLevel(edgeBound(p[0], p[1], p[2], p[3]), tessTolerance * pixelSize(min(min(w[0], w[1]), min(w[2], w[3]))));
    gl_TessLevelOuter[2] = edgeLevel(edgeBound(p[3], p[7], p[11], p[15]), tessTolerance * pixelSize(min(min(w[3], w[7]), min(w[11], w[15]))));
    gl_TessLevelOuter[3] = edgeLevel(edgeBound(p[12], p[13], p[14], p[15]), tessTolerance * pixelSize(min(min(w[12], w[13]), min(w[14], w[15]))));
    for (int k = 1; k < 16; ++k) nearest = min(nearest, w[k]);
    float tolerance = tessTolerance * pixelSize(nearest);
    gl_TessLevelInner[0] = innerLevel(uu + uv, tolerance);
    gl_TessLevelInner[1] = innerLevel(vv + uv, tolerance);
  }
#ifndef SHADOW_CASTER
  // The bound at the coarsest steps along u and v (an edge may have fewer than the inside).
  float nu = min(gl_TessLevelInner[0], min(gl_TessLevelOuter[1], gl_TessLevelOuter[3]));
  float nv = min(gl_TessLevelInner[1], min(gl_TessLevelOuter[0], gl_TessLevelOuter[2]));
  surfaceLift = (uu / (nu * nu) + 2.0 * uv / (nu * nv) + vv / (nv * nv)) / 8.0;
#endif
}
