#version 450 core
#ifdef SHADOW_CASTER_LAYERED
#extension GL_ARB_shader_viewport_layer_array : require
#endif
// Every mesh pass. In: a static vertex drawn per instance (world matrices in storage buffer
// binding 2), or with SKINNED defined a skinned vertex (common/skinning.glsl). With
// SHADOW_CASTER_LAYERED the shadow pass draws every layer of the set in one draw: each instance
// (and each skinned draw) is drawn casterLayerCount times, gl_InstanceID % count picking the layer
// written through gl_Layer from the vertex stage. With CULLED_CASTERS a static draw's instances
// are those the cull pass (cull_casters.comp) listed for this layer: gl_InstanceID indexes the
// list from visibleBase. Out: world position, normal, albedo and texture coordinate, and the clip
// position: the camera's, with SHADOW_CASTER the light's fitted one in the layer drawn, or with
// LAMP_CASTER a lamp slot's in the lamps' map (shadowfit/lamp_caster.glsl). With
// PREVIOUS_POSE (the metrics pass) also where the vertex was in the previous frame.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec3 inAlbedo;
layout(location = 5) in vec2 inTexcoord;
#ifdef SKINNED
layout(location = 3) in uvec4 inJoints;
layout(location = 4) in vec4 inWeights;
#include "common/skinning.glsl"
#else
layout(std430, binding = 2) readonly buffer Instances { mat4 worldFromModel[]; };
#ifdef CULLED_CASTERS
layout(std430, binding = 10) readonly buffer VisibleInstances { uint visibleInstances[]; };
layout(location = 23) uniform int visibleBase;
#endif
#endif

#if defined(SHADOW_CASTER) || defined(LIGHT_CLIP_VARYING)
#include "shadowfit/light_space.glsl"
#endif
#ifdef LIGHT_CLIP_VARYING
// The metrics pass differentiates light coordinates; interpolated varyings stay valid in helper
// invocations, where llvmpipe's storage-buffer loads do not.
out vec4 baseLightClip;
#endif
#ifdef PREVIOUS_POSE
// The temporal flips compare the shadow at a surface point between frames: static geometry never
// moves, a skinned vertex takes the previous frame's bone matrices (common/skinning.glsl).
out vec3 previousWsPosition;
out vec3 previousWsNormal;
#endif
#ifdef LAMP_CASTER
// The lamps' slots: the slot drawn is a buffer record.
#include "shadowfit/lamp_caster.glsl"
#endif
#ifdef SHADOW_CASTER
// Shadow passes: the shadowfit light buffer's scene fit and the crop T of the layer being drawn
// (thesis §3.1).
out float fittedLightDepth;  // exact cropped linear depth, for LightDepth::Linear
layout(location = 21) uniform int casterLayer;       // one layer per draw
layout(location = 22) uniform int casterLayerCount;  // SHADOW_CASTER_LAYERED: every layer in one draw
#elif !defined(LAMP_CASTER)
layout(location = 0) uniform mat4 clipFromWorld;  // the camera's
#endif

// The depth pre-pass and the camera pass must rasterize identical depths.
invariant gl_Position;

#define MESH_VERTEX_STAGE 1
#include "common/mesh_varyings.glsl"

void main() {
#ifdef SHADOW_CASTER_LAYERED
  int layer = gl_InstanceID % casterLayerCount;
  int instance = gl_InstanceID / casterLayerCount;
  gl_Layer = layer;
#elif defined(SHADOW_CASTER)
  int layer = casterLayer;
#if defined(CULLED_CASTERS) && !defined(SKINNED)
  int instance = int(visibleInstances[visibleBase + gl_InstanceID]);
#else
  int instance = gl_InstanceID;
#endif
#elif defined(CULLED_CASTERS) && !defined(SKINNED)
  int instance = int(visibleInstances[visibleBase + gl_InstanceID]);  // the lamps' listed casters
#else
  int instance = gl_InstanceID;
#endif
#ifdef SKINNED
  mat4 worldFromVertex = skinMatrix(inJoints, inWeights);
#else
  mat4 worldFromVertex = worldFromModel[instance];
#endif
  vec4 wsPosition = worldFromVertex * vec4(inPosition, 1.0);
  mesh.wsPosition = wsPosition.xyz;
  // Instances and joints are rigid (rotation + translation), so the 3x3 part moves normals.
  mesh.wsNormal = mat3(worldFromVertex) * inNormal;
  mesh.albedo = inAlbedo;
  mesh.texcoord = inTexcoord;
#ifdef PREVIOUS_POSE
#ifdef SKINNED
  mat4 previousWorldFromVertex = previousSkinMatrix(inJoints, inWeights);
#else
  mat4 previousWorldFromVertex = worldFromVertex;
#endif
  previousWsPosition = (previousWorldFromVertex * vec4(inPosition, 1.0)).xyz;
  previousWsNormal = mat3(previousWorldFromVertex) * inNormal;
#endif
#ifdef LIGHT_CLIP_VARYING
  baseLightClip = shadowfitLight.lightClipFromView * (shadowfitLight.lightViewFromWorld * wsPosition);
#endif
#ifdef SHADOW_CASTER
  gl_Position = shadowfitCasterClip(wsPosition.xyz, layer, fittedLightDepth);
#elif defined(LAMP_CASTER)
  gl_Position = lampCasterPosition(lampCasterClip(wsPosition.xyz));
#else
  gl_Position = clipFromWorld * wsPosition;
#endif
}
