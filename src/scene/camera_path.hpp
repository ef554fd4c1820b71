// A keyframed camera: eye, target and field of view at key times, interpolated with a
// Catmull-Rom spline. The path loops: time t and t + duration() give the same view.
#pragma once

#include <glm/glm.hpp>

#include <vector>

namespace shadowfit {

struct CameraPose {
  glm::vec3 wsEye{0.0f, 2.0f, 5.0f};
  glm::vec3 wsTarget{0.0f};
  float verticalFov = 0.87f;  // radians
};

struct CameraKey {
  double time;  // seconds, increasing; the first key is at 0
  CameraPose pose;
};

class CameraPath {
 public:
  CameraPath() = default;
  // The last key's pose should equal the first's for a seamless loop.
  explicit CameraPath(std::vector<CameraKey> keys);

  CameraPose evaluate(double time) const;
  double duration() const;
  bool empty() const { return keys_.empty(); }
  const std::vector<CameraKey>& keys() const { return keys_; }

 private:
  std::vector<CameraKey> keys_;
};

}  // namespace shadowfit
