// What the lamps' truth comparison reads per camera pixel: written by the lamp metrics pass
// (render/lamp_metrics_pass.hpp, shaders/lamp_metrics.frag), read by the Embree tracer and the
// lamp metrics. GL-free.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadowfit {

// Rows top to bottom, like Image.
struct LampSamples {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> position;      // xyz world, w = 1 on geometry
  std::vector<glm::vec4> normal;        // xyz camera-facing normal
  std::vector<std::uint64_t> receives;  // bit k: lamp k has the pixel as a receiver
  std::vector<std::uint64_t> lit;       // bit k: lamp k's shadow test calls it lit (a subset of receives)
  glm::mat4 clipFromWorld{1.0f};        // the camera this frame was drawn with

  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); }
  bool isGeometry(std::size_t i) const { return position[i].w > 0.5f; }
};

}  // namespace shadowfit
