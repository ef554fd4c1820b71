#version 450 core
// GPU culling of static caster instances per layer of the shadow-map set: one invocation per
// (instance, layer) tests the instance's world box against the layer's fitted rectangle (the crop
// T of shadowfit/light_space.glsl) and appends the instance to that layer's list of the draw's
// indirect command. Nothing reaches the CPU: the shadow pass draws with glDrawElementsIndirect, so
// a layer the fit switched off (its crop throws everything off the map) draws no instance at all.
// Depth is not tested: casters in front of the near plane are pancaked, not culled (thesis §3.4).
layout(local_size_x = 64) in;
#include "shadowfit/light_space.glsl"

struct InstanceBounds {
  vec4 wsMin;  // w: the draw's index
  vec4 wsMax;  // w: the instance's index within its draw
};
layout(std430, binding = 8) readonly buffer Instances { InstanceBounds instances[]; };
// DrawElementsIndirectCommand per (layer, draw): count, instanceCount, firstIndex, baseVertex,
// baseInstance; instanceCount is reset to 0 before every dispatch.
layout(std430, binding = 9) buffer Commands { uint commands[]; };
layout(std430, binding = 10) writeonly buffer Visible { uint visible[]; };
// x: instances in all, y: draws, z: layers; the first instance of each draw follows in `firsts`.
layout(location = 0) uniform ivec3 counts;
layout(std430, binding = 11) readonly buffer Firsts { uint firsts[]; };

void main() {
  int i = int(gl_GlobalInvocationID.x);
  int layer = int(gl_GlobalInvocationID.y);
  if (i >= counts.x || layer >= counts.z) return;
  if (!shadowfitLayerUsed(layer)) return;
  InstanceBounds b = instances[i];
  vec2 lo = vec2(1e30), hi = vec2(-1e30);
  for (int c = 0; c < 8; ++c) {
    vec3 p = mix(b.wsMin.xyz, b.wsMax.xyz, vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1));
    float unused;
    vec4 clip = shadowfitCasterClip(p, layer, unused);
    if (clip.w <= 1e-6) {  // behind a spot: keep the instance
      lo = vec2(-1.0);
      hi = vec2(1.0);
      break;
    }
    lo = min(lo, clip.xy / clip.w);
    hi = max(hi, clip.xy / clip.w);
  }
  if (any(greaterThan(lo, vec2(1.0))) || any(lessThan(hi, vec2(-1.0)))) return;
  int draw = int(b.wsMin.w);
  uint slot = atomicAdd(commands[(layer * counts.y + draw) * 5 + 1], 1u);
  visible[uint(layer * counts.x) + firsts[draw] + slot] = uint(b.wsMax.w);
}
