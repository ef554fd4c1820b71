// The lamps' records as the shaders read them (std430): Lamp of shaders/shadowfit/lamps.glsl,
// LampSlotView of shaders/shadowfit/lamp_slots.glsl and LampFaceBounds of
// shaders/shadowfit/lamp_faces.glsl (tests/contract_test.cpp holds each to the driver's offsets).
#pragma once

#include "lamps/lamp_fit_atlas.hpp"
#include "lamps/lamp_layout.hpp"

#include <cstdint>

#include <glm/glm.hpp>

namespace shadowfit {

// The Lamps block's head, before the records.
struct LampsHeaderGpu {
  glm::ivec4 countFilter;  // the lamps; the filter's size (0 point, 1 bilinear, 3..9) and kind (0 box, 1 Gaussian, 2 Castano)
  glm::vec4 bias;          // ShadowBias: constant, slope, normal offset (slot texels)
};
static_assert(sizeof(LampsHeaderGpu) == 32);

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

// fit-atlas's figures of one lamp face, as the one reduction gathers them.
struct FaceBoundsGpu {
  std::uint32_t minBits[2];
  std::uint32_t maxBits[2];
  std::uint32_t count;
  std::uint32_t demanded;
  std::uint32_t unused[2];
  std::uint32_t demand[kLampDemandBins];
};
static_assert(sizeof(FaceBoundsGpu) == 32 + 4 * kLampDemandBins);

// The record of a slot the CPU laid out (the peers', the coarse S' atlas's): its view, its
// rectangle in texture coordinates of a layer `side` texels across, its layer, texel size, side
// and crop; no request, never from the cache.
inline LampSlotGpu lampSlotRecord(const LampSlot& slot, const LampView& view, int side) {
  const float s = static_cast<float>(side);
  return {view.clipFromWorld,
          glm::vec4(static_cast<float>(slot.x) / s, static_cast<float>(slot.y) / s, static_cast<float>(slot.size) / s,
                    static_cast<float>(slot.size) / s),
          glm::vec4(static_cast<float>(slot.layer), view.texelPerDistance, static_cast<float>(slot.size), 0.0f), slot.crop,
          glm::vec4(0.0f)};
}

}  // namespace shadowfit
