// A scene the testbed renders: static meshes drawn as instances, skinned characters, a camera
// path and two lights. Everything that moves is a function of the time t, so a frame is fully
// determined by t.
#pragma once

#include "scene/camera_path.hpp"
#include "scene/mesh.hpp"
#include "scene/skeleton.hpp"

#include <shadowfit/bounds.hpp>
#include <shadowfit/light.hpp>

#include <functional>
#include <string>
#include <vector>

namespace shadowfit {

// One mesh, drawn once per world transform.
struct StaticMeshSet {
  std::string name;
  StaticMesh mesh;
  std::vector<glm::mat4> worldFromModel;

  Aabb bounds() const;
  std::size_t triangleCount() const { return mesh.triangleCount() * worldFromModel.size(); }
};

struct Character {
  std::string name;
  SkinnedMesh mesh;  // bind pose, model space
  Skeleton skeleton;
  std::function<std::vector<JointPose>(double t)> pose;  // local joint poses at t
  std::function<glm::mat4(double t)> worldFromModel;     // placement at t
  std::vector<Aabb> influenceBounds;                     // filled by Scene::finalize()

  std::vector<glm::mat4> skinMatrices(double t) const;
};

// What changes with t, evaluated once per frame.
struct SceneFrame {
  double time = 0.0;
  CameraPose camera;
  std::vector<std::vector<glm::mat4>> skinMatrices;  // one array per character
  Aabb wsBounds;                                     // all geometry at t
};

struct Scene {
  std::string name;
  std::vector<StaticMeshSet> staticMeshes;
  std::vector<Character> characters;
  CameraPath cameraPath;
  Light sun;
  Light spot;

  // Call once after building: precomputes what evaluate() needs.
  void finalize();

  SceneFrame evaluate(double t) const;
  const Light& light(LightType type) const { return type == LightType::Sun ? sun : spot; }
  const Aabb& staticBounds() const { return wsStaticBounds_; }
  std::size_t triangleCount() const;

 private:
  Aabb wsStaticBounds_;  // cached by finalize(): static geometry never moves
};

}  // namespace shadowfit
