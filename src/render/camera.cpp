#include "render/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace shadowfit {

CameraMatrices cameraMatrices(const CameraPose& pose, float aspect, const Aabb& wsSceneBounds) {
  CameraMatrices m;
  m.wsEye = pose.wsEye;
  glm::vec3 forward = pose.wsTarget - pose.wsEye;
  if (glm::length(forward) < 1e-6f) forward = glm::vec3(0, 0, -1);
  forward = glm::normalize(forward);
  const glm::vec3 up = std::abs(forward.y) > 0.999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
  m.viewFromWorld = glm::lookAtRH(pose.wsEye, pose.wsEye + forward, up);
  // Far reaches the farthest corner of the scene; near is as far out as precision needs. Both are
  // relative to the scene's size (a scene scaled by 0.01 is framed and clipped as at scale 1): near
  // is 1/3000 of the bounds' diagonal (0.02 m on the default scene), at least far / 1e4.
  float farthest = 0.0f, diagonal = 0.0f;
  if (!wsSceneBounds.empty()) {
    for (const glm::vec3& c : wsSceneBounds.corners()) farthest = std::max(farthest, glm::length(c - pose.wsEye));
    diagonal = glm::length(wsSceneBounds.size());
  }
  m.farPlane = std::max(farthest * 1.01f, 1e-6f);
  m.nearPlane = std::max(diagonal / 3000.0f, m.farPlane * 1e-4f);
  m.clipFromView = glm::perspectiveRH_ZO(std::clamp(pose.verticalFov, 0.01f, 3.0f), aspect, m.nearPlane, m.farPlane);
  m.clipFromWorld = m.clipFromView * m.viewFromWorld;
  return m;
}

}  // namespace shadowfit
