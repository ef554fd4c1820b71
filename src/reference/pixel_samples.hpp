// What the ground-truth comparison reads per camera pixel: written by the metrics pass
// (render/metrics_pass.hpp, shaders/metrics.frag), read by the Embree tracer and the metrics.
// GL-free.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace shadowfit {

// Rows top to bottom, like Image. See shaders/metrics.frag for the channels.
struct PixelSamples {
  int width = 0;
  int height = 0;
  std::vector<glm::vec4> position;  // xyz world, w = 1 on geometry
  std::vector<glm::vec4> normal;    // xyz camera-facing normal, w = 1 + N.L for a receiver (0 otherwise)
  std::vector<glm::vec4> shadow;    // x point-sampled visibility, y texels per pixel, z 1 if served, w the layer (-1 none)
  // The temporal comparison (shaders/metrics_previous.frag): where each pixel's surface point was
  // in the previous frame (xyz world), and the previous frame's shadow test there (x the factor,
  // y 1 where it was a receiver then); previousShadow is empty for a first frame, both are empty
  // from MetricsPass::run(false).
  std::vector<glm::vec4> previousPosition;
  std::vector<glm::vec4> previousShadow;
  glm::mat4 clipFromWorld{1.0f};  // the camera this frame was drawn with

  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x); }
  bool isGeometry(std::size_t i) const { return position[i].w > 0.5f; }
  bool isReceiver(std::size_t i) const { return normal[i].w > 0.5f; }
  // A receiver's N.L toward the light (the metrics pass's; 0 where written as w = 1).
  float NdotL(std::size_t i) const { return normal[i].w - 1.0f; }
  bool isServed(std::size_t i) const { return shadow[i].z > 0.5f; }
  int layer(std::size_t i) const { return static_cast<int>(shadow[i].w); }
  bool hasPrevious() const { return !previousShadow.empty(); }
};

}  // namespace shadowfit
