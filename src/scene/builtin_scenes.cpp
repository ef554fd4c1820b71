// The registry of built-in scenes, and the analytic box-over-plane scene used by tests.
#include "scene/builtin_scenes.hpp"

#include "scene/shapes.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace shadowfit {

Scene makeBoxOverPlaneScene() {
  Scene scene;
  scene.name = "box";
  StaticMeshSet plane{"plane", {}, {glm::mat4(1.0f)}};
  shapes::addTiledGround(plane.mesh, {-5.0f, -5.0f}, {5.0f, 5.0f}, 1, 1, glm::vec3(0.7f), glm::vec3(0.7f));
  StaticMeshSet box{"box", {}, {glm::mat4(1.0f)}};
  shapes::addBox(box.mesh, glm::translate(glm::mat4(1.0f), {0.0f, 1.5f, 0.0f}), glm::vec3(1.0f), {0.8f, 0.3f, 0.2f});
  scene.staticMeshes.push_back(std::move(plane));
  scene.staticMeshes.push_back(std::move(box));
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{0.0f, 9.0f, 5.0f}, {0.0f, 0.0f, 0.0f}, glm::radians(50.0f)}}});
  scene.sun.type = LightType::Sun;
  scene.sun.wsDirection = {0.0f, -1.0f, 0.0f};
  scene.spot.type = LightType::Spot;
  scene.spot.wsPosition = {0.0f, 6.0f, 0.0f};
  scene.spot.wsDirection = {0.0f, -1.0f, 0.0f};
  scene.spot.innerHalfAngle = 0.7f;
  scene.spot.outerHalfAngle = 0.8f;
  scene.point.type = LightType::Point;
  scene.point.wsPosition = {0.0f, 6.0f, 0.0f};
  scene.finalize();
  return scene;
}

std::vector<std::string> builtinSceneNames() { return {"default", "box", "smooth", "atrium"}; }

std::optional<Scene> makeBuiltinScene(std::string_view name, const BuiltinSceneOptions& options) {
  if (name == "default") return makeDefaultScene(options);
  if (name == "box") return makeBoxOverPlaneScene();
  if (name == "smooth") return makeSmoothScene();
  if (name == "atrium") return makeAtriumScene();
  return std::nullopt;
}

}  // namespace shadowfit
