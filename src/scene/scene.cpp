#include "scene/scene.hpp"

#include <algorithm>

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

void setControlCage(Character& c, std::vector<std::array<std::uint32_t, 4>> quads) {
  c.mesh.indices.clear();
  for (SkinnedVertex& v : c.mesh.vertices) v.normal = glm::vec3(0.0f);
  for (const std::array<std::uint32_t, 4>& q : quads) {
    for (std::uint32_t i : {q[0], q[1], q[2], q[0], q[2], q[3]}) c.mesh.indices.push_back(i);
    const glm::vec3 p0 = c.mesh.vertices[q[0]].position, p1 = c.mesh.vertices[q[1]].position;
    const glm::vec3 p2 = c.mesh.vertices[q[2]].position, p3 = c.mesh.vertices[q[3]].position;
    const glm::vec3 n = glm::cross(p2 - p0, p3 - p1);  // twice the quad's vector area
    for (std::uint32_t i : q) c.mesh.vertices[i].normal += n;
  }
  for (SkinnedVertex& v : c.mesh.vertices) {
    const float length = glm::length(v.normal);
    v.normal = length > 0.0f ? v.normal / length : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  c.cageQuads = std::move(quads);
}

subdiv::QuadCage controlCage(const Character& c) {
  subdiv::QuadCage cage;
  for (const SkinnedVertex& v : c.mesh.vertices) cage.positions.emplace_back(v.position);
  for (const std::array<std::uint32_t, 4>& q : c.cageQuads)
    cage.quads.push_back({static_cast<int>(q[0]), static_cast<int>(q[1]), static_cast<int>(q[2]), static_cast<int>(q[3])});
  return cage;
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

std::size_t Scene::cageQuadCount() const {
  std::size_t n = 0;
  for (const Character& c : characters) n += c.cageQuads.size();
  return n;
}

bool Scene::hasCutouts() const {
  return std::any_of(staticMeshes.begin(), staticMeshes.end(), [this](const StaticMeshSet& set) { return cutsOut(set); });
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
