#include "scene/scene.hpp"

namespace shadowfit {

Aabb StaticMeshSet::bounds() const {
  const Aabb local = mesh.bounds();
  Aabb world;
  for (const glm::mat4& m : worldFromModel) world.extend(local.transformed(m));
  return world;
}

int Character::findJoint(const std::string& jointName) const {
  for (std::size_t i = 0; i < jointNames.size(); ++i)
    if (jointNames[i] == jointName) return static_cast<int>(i);
  return -1;
}

void Scene::finalize() {
  for (Character& c : characters) c.influenceBounds = jointInfluenceBounds(c.mesh, c.jointCount());
  wsStaticBounds_ = Aabb{};
  for (const StaticMeshSet& set : staticMeshes) wsStaticBounds_.extend(set.bounds());
}

std::size_t Scene::triangleCount() const {
  std::size_t n = 0;
  for (const StaticMeshSet& set : staticMeshes) n += set.triangleCount();
  for (const Character& c : characters) n += c.mesh.triangleCount();
  return n;
}

SceneFrame Scene::evaluate(double t) const {
  SceneFrame frame;
  frame.time = t;
  frame.camera = cameraPath.evaluate(t);
  frame.wsBounds = staticBounds();
  for (const Character& c : characters) {
    frame.skinMatrices.push_back(c.skinMatrices(t));
    frame.wsBounds.extend(skinnedBounds(c.influenceBounds, frame.skinMatrices.back()));
  }
  return frame;
}

}  // namespace shadowfit
