#version 450 core
// Skins a smooth character's control cage (its control points, bind pose) with the frame's bone
// matrices and, for the metrics pass's temporal comparison, the previous frame's: the patches are
// linear in the cage, so skinning the cage skins the surface (patch_points.comp follows).
layout(local_size_x = 64) in;

struct CageVertex {
  vec4 position;  // bind pose, w = 1
  uvec4 joints;
  vec4 weights;
};
layout(std430, binding = 15) readonly buffer CageVertices { CageVertex cage[]; };
layout(std430, binding = 16) writeonly buffer SkinnedCage { vec4 skinnedCage[]; };
layout(std430, binding = 17) writeonly buffer PreviousSkinnedCage { vec4 previousSkinnedCage[]; };
#define PREVIOUS_POSE 1
#include "common/skinning.glsl"

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(cage.length())) return;
  CageVertex v = cage[i];
  skinnedCage[i] = skinMatrix(v.joints, v.weights) * v.position;
  previousSkinnedCage[i] = previousSkinMatrix(v.joints, v.weights) * v.position;
}
