// Linear-blend skinning from the bone-matrix buffer (storage buffer binding 1): each matrix maps
// the bind-pose model to world space. Mirrored on the CPU by skinPosition() in
// src/scene/skeleton.cpp. With PREVIOUS_POSE, also the previous frame's matrices (binding 11;
// SceneGpu keeps them).
layout(std430, binding = 1) readonly buffer SkinMatrices { mat4 skinMatrices[]; };
#ifdef PREVIOUS_POSE
layout(std430, binding = 11) readonly buffer PreviousSkinMatrices { mat4 previousSkinMatrices[]; };

mat4 previousSkinMatrix(uvec4 joints, vec4 weights) {
  return weights.x * previousSkinMatrices[joints.x] + weights.y * previousSkinMatrices[joints.y] +
         weights.z * previousSkinMatrices[joints.z] + weights.w * previousSkinMatrices[joints.w];
}
#endif

mat4 skinMatrix(uvec4 joints, vec4 weights) {
  return weights.x * skinMatrices[joints.x] + weights.y * skinMatrices[joints.y] +
         weights.z * skinMatrices[joints.z] + weights.w * skinMatrices[joints.w];
}
