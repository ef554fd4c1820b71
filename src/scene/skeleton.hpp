// A bone hierarchy and linear-blend skinning. The CPU skinning here mirrors
// shaders/common/skinning.glsl so the ray tracer sees the same surface as the GPU.
#pragma once

#include "scene/mesh.hpp"

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <string>
#include <vector>

namespace shadowfit {

struct Joint {
  std::string name;
  int parent = -1;                // index of the parent joint; parents come before children
  glm::vec3 restTranslation{0};  // offset from the parent in the bind pose
  glm::mat4 inverseBind{1.0f};    // model-from-joint in the bind pose, inverted
};

// Rotations about the joint's own axes (the bind pose has none), for posing by hand.
inline glm::quat aroundX(float radians) { return glm::angleAxis(radians, glm::vec3(1, 0, 0)); }
inline glm::quat aroundY(float radians) { return glm::angleAxis(radians, glm::vec3(0, 1, 0)); }
inline glm::quat aroundZ(float radians) { return glm::angleAxis(radians, glm::vec3(0, 0, 1)); }

// One joint's local transform relative to its parent.
struct JointPose {
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};
  glm::vec3 translation{0};
};

class Skeleton {
 public:
  // Adds a joint at `restTranslation` from `parent` (-1 for the root) and returns its index.
  int addJoint(std::string name, int parent, const glm::vec3& restTranslation);
  // Computes every inverse bind matrix from the rest translations (the bind pose has no rotation).
  void finalizeBindPose();

  const std::vector<Joint>& joints() const { return joints_; }
  std::size_t size() const { return joints_.size(); }
  int find(const std::string& name) const;

  // The rest pose: every joint at its rest translation, unrotated.
  std::vector<JointPose> restPose() const;
  // world-from-joint for each joint, given local poses and the model's placement.
  std::vector<glm::mat4> worldTransforms(const std::vector<JointPose>& pose, const glm::mat4& worldFromModel) const;
  // world-from-bind-pose-model for each joint: what the skinning shader multiplies by.
  std::vector<glm::mat4> skinMatrices(const std::vector<JointPose>& pose, const glm::mat4& worldFromModel) const;

 private:
  std::vector<Joint> joints_;
};

// Linear-blend skinning of one vertex (position and normal), as the vertex shader does it.
glm::vec3 skinPosition(const SkinnedVertex& v, const std::vector<glm::mat4>& skinMatrices);
glm::vec3 skinNormal(const SkinnedVertex& v, const std::vector<glm::mat4>& skinMatrices);

// Per-joint bounds of the bind-pose vertices that joint moves; with skinMatrices they give
// conservative world bounds of the skinned mesh without skinning every vertex.
std::vector<Aabb> jointInfluenceBounds(const SkinnedMesh& mesh, std::size_t jointCount);
Aabb skinnedBounds(const std::vector<Aabb>& influenceBounds, const std::vector<glm::mat4>& skinMatrices);

}  // namespace shadowfit
