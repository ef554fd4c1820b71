// The lamps' slot views (src/lamps/): where each slot's view lives in the lamps' map. Written by
// src/lamps/lamp_shadows.cpp (LampSlotGpu mirrors this struct, std430) for the peers, and by
// shaders/lamp_allocate.comp for fit-atlas (one record per lamp and face there, 6 k + f, a side of
// 0 for a face without a slot). Read by the lookups (shadowfit/lamps.glsl) and the caster draws
// (shadowfit/lamp_caster.glsl).
struct LampSlotView {
  mat4 clipFromWorld;  // depth 0..1
  vec4 rect;           // texture coordinates of the slot: xy its lower corner, zw its size
  vec4 params;         // x the layer, y a texel's world size at view depth 1, z the slot's side in texels (0: none)
  vec4 crop;           // the part of the face's whole view held (lo.xy, hi.xy), before the seam; the peers (-1, -1, 1, 1)
  vec4 state;          // fit-atlas: x the side the face asked for (before the atlas' room), y 1 when its static
                       // depth is last frame's (+cache: same view, same place), else 0
};
#ifndef LAMP_SLOTS_ACCESS
#define LAMP_SLOTS_ACCESS readonly
#endif
#include "shadowfit/bindings.glsl"
#ifndef LAMP_SLOTS_BINDING  // the map's; fit-atlas +shadowed's reduction reads the coarse S' atlas's records instead
#define LAMP_SLOTS_BINDING SHADOWFIT_LAMP_SLOT_BINDING
#endif
layout(std430, binding = LAMP_SLOTS_BINDING) LAMP_SLOTS_ACCESS buffer LampSlotViews { LampSlotView lampSlots[]; };
