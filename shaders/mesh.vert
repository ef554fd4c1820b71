#version 450 core
// Every mesh pass (shadow and camera). In: a static vertex drawn per instance (world matrices in
// storage buffer binding 2), or with SKINNED defined a skinned vertex (common/skinning.glsl).
// Out: world position, normal and albedo, and the position in the pass's clip space.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inAlbedo;
#ifdef SKINNED
layout(location = 3) in uvec4 inJoints;
layout(location = 4) in vec4 inWeights;
#include "common/skinning.glsl"
#else
layout(std430, binding = 2) readonly buffer Instances { mat4 worldFromModel[]; };
#endif

layout(location = 0) uniform mat4 clipFromWorld;  // the camera's or the light's

out VertexOut {
  vec3 wsPosition;
  vec3 wsNormal;
  vec3 albedo;
} vout;

void main() {
#ifdef SKINNED
  mat4 worldFromVertex = skinMatrix(inJoints, inWeights);
#else
  mat4 worldFromVertex = worldFromModel[gl_InstanceID];
#endif
  vec4 wsPosition = worldFromVertex * vec4(inPosition, 1.0);
  vout.wsPosition = wsPosition.xyz;
  // Instances and joints are rigid (rotation + translation), so the 3x3 part moves normals.
  vout.wsNormal = mat3(worldFromVertex) * inNormal;
  vout.albedo = inAlbedo;
  gl_Position = clipFromWorld * wsPosition;
}
