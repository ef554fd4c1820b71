// The example's own check of its lamp shadows: per pixel and lamp, what the shading pass wrote
// ("receives the lamp", "the lookup says shadowed") against a ray cast on the CPU from the pixel's
// surface to the lamp through the example's scene (the box; the ground casts on nothing).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

struct ExampleLamp {
  glm::vec3 position{0.0f};
  float range = 0.0f;
  glm::vec3 direction{0.0f, -1.0f, 0.0f};  // a spot's
  float cosOuter = -2.0f;                  // a spot's cos(outer half-angle); -2 for a point light
};

struct LampAgreement {
  long long receivers = 0;      // (pixel, lamp) pairs both the shader and the CPU call receivers
  long long shadowed = 0;       // of them, those the ray finds shadowed
  long long disagreements = 0;  // of them, the shadow test against the ray
  long long receiverMismatch = 0;  // pairs only one of them calls a receiver (the surface's edges)
  double mismatch() const { return receivers > 0 ? static_cast<double>(disagreements) / static_cast<double>(receivers) : 0.0; }
};

// `depth` the camera depth (0..1, row 0 the bottom), `bits` the shading pass's second target.
LampAgreement checkLampShadows(const std::vector<float>& depth, const std::vector<std::uint32_t>& bits, int width, int height,
                               const glm::mat4& clipFromWorld, const std::vector<ExampleLamp>& lamps, const glm::vec3& boxMin,
                               const glm::vec3& boxMax);
