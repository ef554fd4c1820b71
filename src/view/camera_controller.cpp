#include "view/camera_controller.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace shadowfit {
namespace {

constexpr float kRadiansPerPixel = 0.005f;
constexpr float kMaxPitch = 1.5f;  // just short of straight up or down

glm::vec3 forwardOf(float yaw, float pitch) {
  return {std::cos(pitch) * std::sin(yaw), std::sin(pitch), -std::cos(pitch) * std::cos(yaw)};
}

}  // namespace

const char* toString(CameraMode mode) {
  switch (mode) {
    case CameraMode::Path: return "path";
    case CameraMode::Orbit: return "orbit";
    case CameraMode::Fly: return "fly";
  }
  return "?";
}

void CameraController::startFrom(const CameraPose& pose) {
  const glm::vec3 d = pose.wsTarget - pose.wsEye;
  distance_ = std::max(glm::length(d), 1e-3f);
  const glm::vec3 f = d / distance_;
  yaw_ = std::atan2(f.x, -f.z);
  pitch_ = std::asin(std::clamp(f.y, -1.0f, 1.0f));
  target_ = pose.wsTarget;
  eye_ = pose.wsEye;
  fov_ = pose.verticalFov;
  flySpeed_ = std::max(0.5f, distance_ * 0.5f);
}

void CameraController::drag(const glm::vec2& delta) {
  yaw_ = std::remainder(yaw_ + delta.x * kRadiansPerPixel, 2.0f * glm::pi<float>());  // stays small and exact
  pitch_ = std::clamp(pitch_ - delta.y * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
  if (mode == CameraMode::Orbit) eye_ = target_ - distance_ * forwardOf(yaw_, pitch_);
}

void CameraController::scroll(float steps) {
  const float factor = std::pow(0.9f, steps);
  if (mode == CameraMode::Fly) {
    flySpeed_ = std::clamp(flySpeed_ / factor, 0.05f, 500.0f);
  } else {
    distance_ = std::clamp(distance_ * factor, 0.05f, 1e5f);
    eye_ = target_ - distance_ * forwardOf(yaw_, pitch_);
  }
}

void CameraController::move(const glm::vec3& v, float seconds) {
  if (mode != CameraMode::Fly || glm::length(v) == 0.0f) return;
  const glm::vec3 forward = forwardOf(yaw_, pitch_);
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  eye_ += flySpeed_ * seconds * (v.x * forward + v.y * right + v.z * glm::vec3(0.0f, 1.0f, 0.0f));
}

CameraPose CameraController::pose() const {
  const glm::vec3 forward = forwardOf(yaw_, pitch_);
  if (mode == CameraMode::Fly) return CameraPose{eye_, eye_ + forward, fov_};
  return CameraPose{target_ - distance_ * forward, target_, fov_};
}

}  // namespace shadowfit
