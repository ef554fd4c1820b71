#version 450 core
// fit-atlas +cache (src/lamps/lamp_slot_cache.cpp): one quad per slot record (gl_VertexID / 6), on
// the slot's rectangle of the layer, for lamp_cache_copy.frag. Restore (into the cleared map): the
// slots whose static depth is last frame's (state.y), from the cache. Store (into the cache): the
// slots whose static depth was just drawn. Other records make no fragments.
#include "shadowfit/lamp_slots.glsl"

layout(location = SHADOWFIT_LOC_LAMP_CACHE_STORING) uniform int storing;  // 0 restore, 1 store

void main() {
  int record = gl_VertexID / 6;
  const vec2 corners[6] = vec2[6](vec2(0.0, 0.0), vec2(1.0, 0.0), vec2(1.0, 1.0), vec2(0.0, 0.0), vec2(1.0, 1.0), vec2(0.0, 1.0));
  LampSlotView view = lampSlots[record];
  bool hit = view.state.y > 0.5;
  bool drawn = view.params.z > 0.0 && (storing == 0 ? hit : !hit);
  vec2 uv = view.rect.xy + corners[gl_VertexID % 6] * view.rect.zw;
  gl_Position = drawn ? vec4(uv * 2.0 - 1.0, 0.0, 1.0) : vec4(0.0, 0.0, 0.0, 1.0);  // a point: no area, no fragments
}
