#version 450 core
// Smooth characters (smooth_patch.tesc / .tese draw them): one vertex per patch, the patch
// patchBase + the control stage's gl_PrimitiveID. For the layered shadow pass each patch is drawn once per layer
// (instances), the layer passed on.
#ifdef SHADOW_CASTER_LAYERED
layout(location = 22) uniform int casterLayerCount;
flat out int vertexLayer;
#endif

void main() {
#ifdef SHADOW_CASTER_LAYERED
  vertexLayer = gl_InstanceID % casterLayerCount;
#endif
  gl_Position = vec4(0.0);
}
