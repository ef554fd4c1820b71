// The viewer's camera: the scene's own path, an orbit around a target (drag to turn, scroll to
// zoom) or a fly camera (drag to look, WASD to move, scroll for speed). State and input only, no
// window: the viewer feeds it mouse deltas and held keys.
#pragma once

#include "scene/camera_path.hpp"

#include <glm/glm.hpp>

namespace shadowfit {

enum class CameraMode { Path, Orbit, Fly };
const char* toString(CameraMode mode);

class CameraController {
 public:
  // Starts the orbit and fly cameras from `pose` (e.g. the path's pose when the user switches).
  void startFrom(const CameraPose& pose);

  // Mouse drag in pixels: orbit turns around the target; fly turns the view.
  void drag(const glm::vec2& deltaPixels);
  // Scroll: orbit moves closer / farther; fly changes speed.
  void scroll(float steps);
  // Fly movement for `seconds` with the held keys: forward/back, left/right, down/up in [-1, 1].
  void move(const glm::vec3& forwardRightUp, float seconds);

  CameraPose pose() const;
  float flySpeed() const { return flySpeed_; }

  CameraMode mode = CameraMode::Path;

 private:
  glm::vec3 target_{0.0f};
  glm::vec3 eye_{0.0f, 2.0f, 5.0f};
  float yaw_ = 0.0f;    // radians about +y, 0 looking down -z
  float pitch_ = 0.0f;  // radians, positive looking up
  float distance_ = 5.0f;
  float fov_ = 0.87f;
  float flySpeed_ = 3.0f;  // m/s
};

}  // namespace shadowfit
