// A lamp caster draw (LAMP_CASTER: mesh.vert, smooth_patch.tesc / .tese): the slot being drawn is
// a record of the slot buffer, which the CPU need not know (fit-atlas writes it on the GPU). The
// slot's clip position is mapped into its rectangle of the whole layer and four clip distances
// cut it there, so one viewport (the layer) serves every slot; a slot of side 0 (a face fit-atlas
// gave none), and a cached one while the static casters are drawn, clips every vertex.
#include "shadowfit/lamp_slots.glsl"

layout(location = SHADOWFIT_LAMP_CASTER_SLOT_LOCATION) uniform int lampCasterSlot;
// 1 while the static casters are drawn: fit-atlas +cache skips the slots whose static depth came
// from the cache (state.y).
layout(location = SHADOWFIT_LAMP_CASTER_STATIC_LOCATION) uniform int lampCasterStatic;

// The slot's clip position of a world point.
vec4 lampCasterClip(vec3 wsPosition) { return lampSlots[lampCasterSlot].clipFromWorld * vec4(wsPosition, 1.0); }

#ifndef LAMP_CASTER_CULL_ONLY
// The layer's clip position of the slot's `clip`, with the slot's edges as clip distances.
vec4 lampCasterPosition(vec4 clip) {
  LampSlotView view = lampSlots[lampCasterSlot];
  bool none = view.params.z <= 0.0 || (lampCasterStatic != 0 && view.state.y > 0.5);
  gl_ClipDistance[0] = none ? -1.0 : clip.w + clip.x;
  gl_ClipDistance[1] = none ? -1.0 : clip.w - clip.x;
  gl_ClipDistance[2] = none ? -1.0 : clip.w + clip.y;
  gl_ClipDistance[3] = none ? -1.0 : clip.w - clip.y;
  // Slot NDC n onto layer NDC: (rect.xy + (n / 2 + 1 / 2) rect.zw) 2 - 1, times w.
  vec2 offset = 2.0 * view.rect.xy + view.rect.zw - 1.0;
  return vec4(view.rect.zw * clip.xy + offset * clip.w, clip.zw);
}

// The engine's caster vertex stage (ShadowAtlas::drawCasters): gl_Position of a world point in
// the pass's slot, its clip distances 0..3 written.
vec4 shadowfitLampCasterPosition(vec3 wsPosition) { return lampCasterPosition(lampCasterClip(wsPosition)); }
#endif
