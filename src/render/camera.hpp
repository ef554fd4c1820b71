// The camera's matrices for a pose, with near/far chosen from the scene's bounds.
#pragma once

#include "scene/camera_path.hpp"

#include <shadowfit/bounds.hpp>

#include <glm/glm.hpp>

namespace shadowfit {

struct CameraMatrices {
  glm::mat4 viewFromWorld{1.0f};
  glm::mat4 clipFromView{1.0f};  // perspective, depth in [0, 1]
  glm::mat4 clipFromWorld{1.0f};
  glm::vec3 wsEye{0.0f};
  float nearPlane = 0.05f;
  float farPlane = 100.0f;
};

CameraMatrices cameraMatrices(const CameraPose& pose, float aspect, const Aabb& wsSceneBounds);

}  // namespace shadowfit
