/// @file
/// Read-backs of a ShadowAtlas for tests and tools (each a stall for fit-atlas, whose layout lives
/// on the GPU): never on the frame's path.
#pragma once

#include <shadowfit/shadow_atlas.hpp>

#include <vector>

namespace shadowfit::probe {

/// One slot of the lamps' map as the last frame laid it out.
struct LampSlotRead {
  LampId lamp = 0;  ///< its lamp
  int face = 0;     ///< the lamp's cube face (0 for a spot)
  int layer = 0;    ///< the map's layer
  int x = 0;        ///< its lower left texel, x
  int y = 0;        ///< its lower left texel, y
  int size = 0;     ///< its side in texels
};

/// Every slot of the last frame (after drawCasters(Shadow) or fit()), in lamp and face order.
std::vector<LampSlotRead> readLampSlots(const ShadowAtlas& atlas);

}  // namespace shadowfit::probe
