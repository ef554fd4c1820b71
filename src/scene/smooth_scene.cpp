// The built-in scene "smooth" (see builtin_scenes.hpp).
#include "scene/builtin_scenes.hpp"

#include "scene/serpent_character.hpp"
#include "scene/shapes.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace shadowfit {

Scene makeSmoothScene() {
  Scene scene;
  scene.name = "smooth";
  StaticMeshSet ground{"ground", {}, {glm::mat4(1.0f)}};
  shapes::addTiledGround(ground.mesh, {-8.0f, -6.0f}, {8.0f, 8.0f}, 16, 14, {0.55f, 0.52f, 0.47f}, {0.62f, 0.60f, 0.55f});
  StaticMeshSet wall{"wall", {}, {glm::mat4(1.0f)}};
  shapes::addBox(wall.mesh, glm::translate(glm::mat4(1.0f), {0.0f, 1.75f, -1.6f}), {7.0f, 3.5f, 0.3f}, {0.42f, 0.41f, 0.38f});
  scene.staticMeshes.push_back(std::move(ground));
  scene.staticMeshes.push_back(std::move(wall));
  // The serpent rears up 1.3 m in front of the wall, its tail along it.
  scene.characters.push_back(makeSerpentCharacter(glm::rotate(glm::translate(glm::mat4(1.0f), {0.3f, 0.0f, -0.3f}),
                                                              glm::radians(90.0f), glm::vec3(0, 1, 0))));

  auto key = [](double t, glm::vec3 eye, glm::vec3 target, float fovDegrees) {
    return CameraKey{t, CameraPose{eye, target, glm::radians(fovDegrees)}};
  };
  // The creature and its shadow on the wall, a close-up of the shadow of its head (where a fitted
  // map magnifies the outline most), and back.
  scene.cameraPath = CameraPath({
      key(0.0, {4.0f, 2.6f, 6.0f}, {0.2f, 1.5f, -1.0f}, 50.0f),
      key(4.0, {-0.5f, 2.4f, 2.8f}, {0.8f, 2.2f, -1.45f}, 45.0f),
      key(8.0, {-1.2f, 2.5f, 1.3f}, {0.9f, 2.4f, -1.45f}, 35.0f),
      key(12.0, {4.0f, 2.6f, 6.0f}, {0.2f, 1.5f, -1.0f}, 50.0f),
  });
  // A sun behind the camera's right shoulder throws the creature onto the wall.
  scene.sun.type = LightType::Sun;
  scene.sun.wsDirection = glm::normalize(glm::vec3(-0.45f, -0.4f, -1.0f));
  scene.sun.color = {1.0f, 0.95f, 0.85f};
  scene.sun.intensity = 2.2f;
  // A spot 1.3 m in front of the creature, 1.15 m from the wall: its shadow there about twice its
  // size.
  scene.spot.type = LightType::Spot;
  scene.spot.wsPosition = {0.9f, 2.4f, 1.0f};
  scene.spot.wsDirection = glm::normalize(glm::vec3(0.4f, 1.9f, -1.45f) - scene.spot.wsPosition);
  scene.spot.innerHalfAngle = 0.6f;
  scene.spot.outerHalfAngle = 0.75f;
  scene.spot.color = {1.0f, 0.9f, 0.75f};
  scene.spot.intensity = 1.8f;
  scene.point.type = LightType::Point;
  scene.point.wsPosition = {1.5f, 2.6f, 1.5f};
  scene.point.color = {1.0f, 0.85f, 0.65f};
  scene.point.intensity = 2.0f;
  scene.finalize();
  return scene;
}

}  // namespace shadowfit
