#version 450 core
#ifdef SHADOW_CASTER_LAYERED
#extension GL_ARB_shader_viewport_layer_array : require
#endif
// A smooth character's patch at the tessellator's (u, v): the position on the bicubic geometry
// patch, the normal from ACC's tangent patches (continuous across every edge), albedo and texture
// coordinate blended from the corners. Its outputs are mesh.vert's, for the same fragment shaders
// and the same defines: the camera's clip position, or with SHADOW_CASTER the layer's fitted one.
//
// Watertight: a vertex on a patch edge takes its position from the edge's cubic alone, at the
// parameter k / N recovered from the tessellator's coordinate (equal spacing: the edge's N
// segments end at k / N) and always run from the edge's lower-indexed cage vertex. The two
// patches sharing an edge then compute the same points in the same order: bit-identical vertices,
// whatever the tessellator's rounding of 1 - u.
layout(quads, equal_spacing, ccw) in;

#include "common/smooth_patch.glsl"
#if defined(SHADOW_CASTER) || defined(LIGHT_CLIP_VARYING)
#include "shadowfit/light_space.glsl"
#endif
#ifdef LIGHT_CLIP_VARYING
out vec4 baseLightClip;
#endif
#ifdef PREVIOUS_POSE
out vec3 previousWsPosition;
out vec3 previousWsNormal;
#endif
#ifdef SHADOW_CASTER
out float fittedLightDepth;
layout(location = 21) uniform int casterLayer;
#ifdef SHADOW_CASTER_LAYERED
patch in int patchLayer;
#endif
#else
#ifdef LAMP_CASTER
#include "shadowfit/lamp_caster.glsl"
#else
layout(location = 0) uniform mat4 clipFromWorld;
#endif
patch in float surfaceLift;  // smooth_patch.tesc: the chords' distance bound, world units
#endif

invariant gl_Position;

#define MESH_VERTEX_STAGE 1
#include "common/mesh_varyings.glsl"

// Point k (0..39: geometry, u-tangent, v-tangent) of this patch, in the current or previous pose.
vec3 point(int k, bool previous) {
  k += kPatchPoints * patchIndex();
#ifdef PREVIOUS_POSE
  if (previous) return previousPatchPoints[k].xyz;
#endif
  return patchPoints[k].xyz;
}

// Edge e's cubic (from corner e to corner e + 1) at `along`, evaluated from the edge's
// lower-indexed cage vertex at k / level.
vec3 onEdge(int e, float along, float level, bool previous) {
  bool reversed = (int(patchCorners[4 * patchIndex()].texcoord.z) & (1 << e)) != 0;
  vec3 q[4];
  for (int m = 0; m < 4; ++m) {
    int n = reversed ? 3 - m : m;  // grid steps from corner e
    ivec2 ij = e == 0 ? ivec2(n, 0) : e == 1 ? ivec2(3, n) : e == 2 ? ivec2(3 - n, 3) : ivec2(0, 3 - n);
    q[m] = point(ij.x + 4 * ij.y, previous);
  }
  float k = round(along * level);
  vec4 w = bernstein3((reversed ? level - k : k) / level);
  return w.x * q[0] + w.y * q[1] + w.z * q[2] + w.w * q[3];
}

vec3 position(vec2 uv, bool previous) {
  // On an edge: the edge's own curve (corner vertices sit on two edges; either gives the corner).
  if (uv.y == 0.0) return onEdge(0, uv.x, gl_TessLevelOuter[1], previous);
  if (uv.x == 1.0) return onEdge(1, uv.y, gl_TessLevelOuter[2], previous);
  if (uv.y == 1.0) return onEdge(2, 1.0 - uv.x, gl_TessLevelOuter[3], previous);
  if (uv.x == 0.0) return onEdge(3, 1.0 - uv.y, gl_TessLevelOuter[0], previous);
  vec4 bu = bernstein3(uv.x), bv = bernstein3(uv.y);
  vec3 p = vec3(0.0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) p += bu[i] * bv[j] * point(i + 4 * j, previous);
  return p;
}

vec3 normal(vec2 uv, bool previous) {
  vec3 bu2 = bernstein2(uv.x), bv2 = bernstein2(uv.y);
  vec4 bu3 = bernstein3(uv.x), bv3 = bernstein3(uv.y);
  vec3 du = vec3(0.0), dv = vec3(0.0);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 3; ++i) {
      du += bu2[i] * bv3[j] * point(16 + i + 3 * j, previous);  // tu[i + 3 j]
      dv += bu3[j] * bv2[i] * point(28 + j + 4 * i, previous);  // tv[j + 4 i]
    }
  vec3 n = cross(du, dv);
  float length2 = dot(n, n);
  return length2 > 0.0 ? n * inversesqrt(length2) : vec3(0.0, 1.0, 0.0);
}

void main() {
  vec2 uv = gl_TessCoord.xy;
  vec3 wsPosition = position(uv, false);
  vec3 wsNormal = normal(uv, false);
  mesh.wsNormal = wsNormal;
#ifdef SHADOW_CASTER
  mesh.wsPosition = wsPosition;
#else
  // The shaded point on the patch's side of its chord (smooth_patch.tesc); the rasterised one stays.
  mesh.wsPosition = wsPosition + surfaceLift * wsNormal;
#endif
  // Corners 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1) blended bilinearly.
  vec4 w = vec4((1.0 - uv.x) * (1.0 - uv.y), uv.x * (1.0 - uv.y), uv.x * uv.y, (1.0 - uv.x) * uv.y);
  int c = 4 * patchIndex();
  mesh.albedo = w.x * patchCorners[c].albedo.rgb + w.y * patchCorners[c + 1].albedo.rgb +
                w.z * patchCorners[c + 2].albedo.rgb + w.w * patchCorners[c + 3].albedo.rgb;
  mesh.texcoord = w.x * patchCorners[c].texcoord.xy + w.y * patchCorners[c + 1].texcoord.xy +
                  w.z * patchCorners[c + 2].texcoord.xy + w.w * patchCorners[c + 3].texcoord.xy;
#ifdef PREVIOUS_POSE
  previousWsNormal = normal(uv, true);
  previousWsPosition = position(uv, true) + surfaceLift * previousWsNormal;
#endif
#ifdef LIGHT_CLIP_VARYING
  baseLightClip = shadowfitLight.lightClipFromView * (shadowfitLight.lightViewFromWorld * vec4(wsPosition, 1.0));
#endif
#ifdef SHADOW_CASTER
#ifdef SHADOW_CASTER_LAYERED
  int layer = patchLayer;
  gl_Layer = layer;
#else
  int layer = casterLayer;
#endif
  gl_Position = shadowfitCasterClip(wsPosition, layer, fittedLightDepth);
#elif defined(LAMP_CASTER)
  gl_Position = lampCasterPosition(lampCasterClip(wsPosition));
#else
  gl_Position = clipFromWorld * vec4(wsPosition, 1.0);
#endif
}
