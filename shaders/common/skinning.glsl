// Linear-blend skinning from the bone-matrix buffer (storage buffer binding 1): each matrix maps
// the bind-pose model to world space. Mirrored on the CPU by skinPosition() in
// src/scene/skeleton.cpp.
layout(std430, binding = 1) readonly buffer SkinMatrices { mat4 skinMatrices[]; };

mat4 skinMatrix(uvec4 joints, vec4 weights) {
  return weights.x * skinMatrices[joints.x] + weights.y * skinMatrices[joints.y] +
         weights.z * skinMatrices[joints.z] + weights.w * skinMatrices[joints.w];
}
