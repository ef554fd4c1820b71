// The per-frame constants every testbed pass reads: the Frame uniform block of
// shaders/common/frame.glsl (std140, vec4s only; tests/contract_test.cpp holds it to the driver's offsets).
#pragma once

#include <glm/glm.hpp>

namespace shadowfit {

struct FrameUniforms {
  glm::vec4 wsCameraPosition;
  glm::vec4 wsLightDirection;
  glm::vec4 wsLightPosition;
  glm::vec4 lightRadiance;
  glm::vec4 spotCosines;
  glm::vec4 ambient;
};

}  // namespace shadowfit
