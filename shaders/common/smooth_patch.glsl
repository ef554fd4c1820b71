// Smooth characters as ACC patches (src/subdiv/acc_patches.hpp): each frame the compute passes
// (skin_cage.comp, patch_points.comp) write every patch's control points in world space, 40 per
// patch: the bicubic geometry patch b[i + 4 j] (points 0-15), the u-tangent patch tu[i + 3 j]
// (16-27; quadratic in u, cubic in v) and the v-tangent patch tv[i + 4 j] (28-39; cubic in u,
// quadratic in v). The tessellation stages read them by patch (patchIndex()).
layout(std430, binding = 12) readonly buffer PatchPoints { vec4 patchPoints[]; };
#ifdef PREVIOUS_POSE
layout(std430, binding = 13) readonly buffer PreviousPatchPoints { vec4 previousPatchPoints[]; };
#endif
// Per patch: its four corners' albedo (rgb) and texture coordinate (xy), and in corner 0's
// texcoord.z the edges (bit k for edge k, from corner k to corner k + 1) whose first cage vertex
// has the larger index, as a small whole number: those evaluate their curve from the other end
// (smooth_patch.tese: watertight edges).
struct PatchCorner {
  vec4 albedo;
  vec4 texcoord;
};
layout(std430, binding = 14) readonly buffer PatchCorners { PatchCorner patchCorners[]; };

const int kPatchPoints = 40;

// Patches are drawn a few at a time (SmoothPatchesGpu::draw): this draw's first one.
layout(location = 27) uniform int patchBase;
int patchIndex() { return patchBase + gl_PrimitiveID; }

vec3 patchPoint(int patchIndex, int k) { return patchPoints[kPatchPoints * patchIndex + k].xyz; }

vec4 bernstein3(float t) {
  float s = 1.0 - t;
  return vec4(s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t);
}
vec3 bernstein2(float t) {
  float s = 1.0 - t;
  return vec3(s * s, 2.0 * t * s, t * t);
}
