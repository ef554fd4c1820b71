#include "scene/skeleton.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <stdexcept>

namespace shadowfit {

int Skeleton::addJoint(std::string name, int parent, const glm::vec3& restTranslation) {
  if (parent >= static_cast<int>(joints_.size())) throw std::invalid_argument("joint parent must come first");
  joints_.push_back({std::move(name), parent, restTranslation, glm::mat4(1.0f)});
  return static_cast<int>(joints_.size() - 1);
}

void Skeleton::finalizeBindPose() {
  const std::vector<glm::mat4> bind = worldTransforms(restPose(), glm::mat4(1.0f));
  for (std::size_t i = 0; i < joints_.size(); ++i) joints_[i].inverseBind = glm::inverse(bind[i]);
}

int Skeleton::find(const std::string& name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<JointPose> Skeleton::restPose() const {
  std::vector<JointPose> pose(joints_.size());
  for (std::size_t i = 0; i < joints_.size(); ++i) pose[i].translation = joints_[i].restTranslation;
  return pose;
}

std::vector<glm::mat4> Skeleton::worldTransforms(const std::vector<JointPose>& pose,
                                                 const glm::mat4& worldFromModel) const {
  std::vector<glm::mat4> world(joints_.size());
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    const glm::mat4 local = glm::translate(glm::mat4(1.0f), pose[i].translation) * glm::mat4_cast(pose[i].rotation);
    const int parent = joints_[i].parent;
    world[i] = (parent < 0 ? worldFromModel : world[static_cast<std::size_t>(parent)]) * local;
  }
  return world;
}

std::vector<glm::mat4> Skeleton::skinMatrices(const std::vector<JointPose>& pose,
                                              const glm::mat4& worldFromModel) const {
  std::vector<glm::mat4> skin = worldTransforms(pose, worldFromModel);
  for (std::size_t i = 0; i < joints_.size(); ++i) skin[i] = skin[i] * joints_[i].inverseBind;
  return skin;
}

namespace {

glm::mat4 blendedMatrix(const SkinnedVertex& v, const std::vector<glm::mat4>& skinMatrices) {
  return v.weights.x * skinMatrices[v.joints.x] + v.weights.y * skinMatrices[v.joints.y] +
         v.weights.z * skinMatrices[v.joints.z] + v.weights.w * skinMatrices[v.joints.w];
}

}  // namespace

glm::vec3 skinPosition(const SkinnedVertex& v, const std::vector<glm::mat4>& skinMatrices) {
  return glm::vec3(blendedMatrix(v, skinMatrices) * glm::vec4(v.position, 1.0f));
}

glm::vec3 skinNormal(const SkinnedVertex& v, const std::vector<glm::mat4>& skinMatrices) {
  // Joints carry rotation and translation only, so the blended upper 3x3 transforms normals.
  return glm::normalize(glm::mat3(blendedMatrix(v, skinMatrices)) * v.normal);
}

std::vector<Aabb> jointInfluenceBounds(const SkinnedMesh& mesh, std::size_t jointCount) {
  std::vector<Aabb> bounds(jointCount);
  for (const SkinnedVertex& v : mesh.vertices)
    for (int k = 0; k < 4; ++k)
      if (v.weights[k] > 0.0f && v.joints[k] < jointCount) bounds[v.joints[k]].extend(v.position);
  return bounds;
}

Aabb skinnedBounds(const std::vector<Aabb>& influenceBounds, const std::vector<glm::mat4>& skinMatrices) {
  // A blended vertex is a convex combination of its joints' transforms of it, so it lies in the
  // hull of the per-joint transformed boxes.
  Aabb out;
  for (std::size_t j = 0; j < influenceBounds.size() && j < skinMatrices.size(); ++j)
    out.extend(influenceBounds[j].transformed(skinMatrices[j]));
  return out;
}

}  // namespace shadowfit
