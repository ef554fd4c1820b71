// The lamp and slot records as the shaders read them (std430): Lamp of shaders/common/lamps.glsl
// and LampSlotView of shaders/common/lamp_slots.glsl.
#pragma once

#include <glm/glm.hpp>

namespace shadowfit {

struct LampGpu {
  glm::vec4 positionReach;
  glm::vec4 directionKind;
  glm::vec4 radiance;
  glm::vec4 cosines;  // cos inner, cos outer, tan of a face's half-angle
  glm::ivec4 faceSlotsA, faceSlotsB;  // faces 0..3 and 4..5
};
static_assert(sizeof(LampGpu) == 96);

struct LampSlotGpu {
  glm::mat4 clipFromWorld;
  glm::vec4 rect;
  glm::vec4 params;  // layer, texel per distance, side (0: no slot), unused
  glm::vec4 crop;
  glm::vec4 state;  // requested side, 1 when the static depth comes from the cache
};
static_assert(sizeof(LampSlotGpu) == 128);

}  // namespace shadowfit
