// Where an area light's shadow rays aim (RayScene::traceVisibility): points on the unit disc,
// stratified (a Hammersley set, so any count covers the disc evenly), each receiver's set turned
// by its own fixed offset (Cranley-Patterson rotation) so neighbouring pixels' errors do not
// line up into bands, and every run is the same.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace shadowfit {

// The square [0, 1)^2 onto the unit disc, area-preserving (Shirley and Chiu's concentric map).
glm::vec2 concentricDisc(glm::vec2 u);

// `count` stratified points on the unit disc for the receiver numbered `seed`.
void stratifiedDisc(int count, std::uint32_t seed, std::vector<glm::vec2>& out);

}  // namespace shadowfit
