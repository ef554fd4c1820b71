/// @file
/// Axis-aligned bounding boxes, the currency of every light fit.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <limits>

namespace shadowfit {

/// A world-space axis-aligned box; default-constructed it is empty (min > max).
struct Aabb {
  glm::vec3 min{std::numeric_limits<float>::max()};   ///< smallest corner
  glm::vec3 max{-std::numeric_limits<float>::max()};  ///< largest corner


  /// True when nothing was added.
  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  /// Grows the box to hold p.
  void extend(const glm::vec3& p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
  /// Grows the box to hold b (nothing for an empty b).
  void extend(const Aabb& b) {
    if (!b.empty()) {
      extend(b.min);
      extend(b.max);
    }
  }
  /// The middle of the box.
  glm::vec3 center() const { return 0.5f * (min + max); }
  /// max - min.
  glm::vec3 size() const { return max - min; }
  /// The eight corners.
  std::array<glm::vec3, 8> corners() const {
    return {glm::vec3{min.x, min.y, min.z}, glm::vec3{max.x, min.y, min.z},
            glm::vec3{min.x, max.y, min.z}, glm::vec3{max.x, max.y, min.z},
            glm::vec3{min.x, min.y, max.z}, glm::vec3{max.x, min.y, max.z},
            glm::vec3{min.x, max.y, max.z}, glm::vec3{max.x, max.y, max.z}};
  }
  /// The box that holds this one after transforming it by m (an affine map).
  Aabb transformed(const glm::mat4& m) const {
    Aabb out;
    if (empty()) return out;
    for (const glm::vec3& c : corners()) out.extend(glm::vec3(m * glm::vec4(c, 1.0f)));
    return out;
  }
};

}  // namespace shadowfit
