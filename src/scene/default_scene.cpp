// The built-in default scene (see builtin_scenes.hpp). Units are metres, y is up.
#include "scene/builtin_scenes.hpp"

#include "scene/scene_lights.hpp"
#include "scene/shapes.hpp"
#include "scene/walker_character.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace shadowfit {
namespace {

constexpr double kLoopSeconds = 24.0;  // camera path and the walker's lap
const glm::vec3 kWalkCenter(0.0f, 0.0f, 2.0f);
constexpr float kWalkRadius = 3.0f;

// One block of architecture: a colonnade under a beam, an arch and a railing of thin bars.
StaticMesh makeArchitectureBlock() {
  StaticMesh m;
  const glm::vec3 stone(0.72f, 0.68f, 0.60f), marble(0.85f, 0.83f, 0.78f), iron(0.25f, 0.25f, 0.28f);
  // Colonnade along x at z = -6: its shadows, 8 m long under the low sun, cross the plaza.
  for (int i = 0; i < 8; ++i) {
    const float x = -8.75f + 2.5f * static_cast<float>(i);
    shapes::addBox(m, glm::translate(glm::mat4(1.0f), {x, 0.15f, -6.0f}), {0.9f, 0.3f, 0.9f}, stone);
    shapes::addTube(m, {x, 0.3f, -6.0f}, {x, 4.7f, -6.0f}, 0.32f, 0.27f, 64, 40, marble);
    shapes::addBox(m, glm::translate(glm::mat4(1.0f), {x, 4.85f, -6.0f}), {0.8f, 0.3f, 0.8f}, stone);
  }
  shapes::addBox(m, glm::translate(glm::mat4(1.0f), {0.0f, 5.25f, -6.0f}), {18.7f, 0.5f, 0.9f}, stone);
  // A free-standing arch facing +z.
  shapes::addArch(m, glm::translate(glm::mat4(1.0f), {-6.5f, 0.0f, -0.5f}), 2.4f, 2.6f, 0.5f, 0.7f, 64, stone);
  // A railing of thin bars along z = 6.5: many long, thin shadows.
  const float x0 = 1.0f, x1 = 9.0f;
  for (int i = 0; i <= 40; ++i) {
    const float x = x0 + (x1 - x0) * static_cast<float>(i) / 40.0f;
    shapes::addTube(m, {x, 0.0f, 6.5f}, {x, 1.05f, 6.5f}, 0.02f, 0.02f, 8, 1, iron);
  }
  for (float y : {0.12f, 1.08f})
    shapes::addBox(m, glm::translate(glm::mat4(1.0f), {0.5f * (x0 + x1), y, 6.5f}), {x1 - x0 + 0.1f, 0.06f, 0.06f}, iron);
  return m;
}

// Copy k of the block: k = 0 at the origin, the others on a 28 m grid, nearest first.
std::vector<glm::mat4> blockPlacements(int copies) {
  std::vector<glm::ivec2> cells;
  const int reach = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(copies)))) + 1;
  for (int z = -reach; z <= reach; ++z)
    for (int x = -reach; x <= reach; ++x) cells.emplace_back(x, z);
  std::stable_sort(cells.begin(), cells.end(), [](const glm::ivec2& a, const glm::ivec2& b) {
    return a.x * a.x + a.y * a.y < b.x * b.x + b.y * b.y;
  });
  std::vector<glm::mat4> placements;
  for (int k = 0; k < copies; ++k) {
    const glm::ivec2 c = cells[static_cast<std::size_t>(k)];
    placements.push_back(glm::translate(glm::mat4(1.0f), {28.0f * static_cast<float>(c.x), 0.0f, 28.0f * static_cast<float>(c.y)}));
  }
  return placements;
}

glm::mat4 walkerPlacement(double t) {
  const double angle = glm::two_pi<double>() * t / kLoopSeconds;
  const glm::vec3 position = kWalkCenter + kWalkRadius * glm::vec3(std::cos(angle), 0.0, std::sin(angle));
  const glm::vec3 heading(-std::sin(angle), 0.0, std::cos(angle));  // direction of travel
  const float yaw = std::atan2(heading.x, heading.z);
  return glm::rotate(glm::translate(glm::mat4(1.0f), position), yaw, glm::vec3(0, 1, 0));
}

// The lattice screen: a 3 m x 2 m vertical quad facing +x at x = 4 (the low sun throws its
// shadow toward -x, over the walker's circle), its alpha a 64 x 64 lattice of 4-texel bars every
// 16 texels, tiled twice across the quad (so the truth's wrap and the sampler's repeat agree).
void addLatticeScreen(Scene& scene) {
  StaticMeshSet screen{"lattice screen", {}, {glm::mat4(1.0f)}, static_cast<int>(scene.materials.size())};
  const glm::vec3 normal(1.0f, 0.0f, 0.0f), albedo(0.35f, 0.30f, 0.25f);
  for (const glm::vec2 c : {glm::vec2(0.0f, 0.0f), glm::vec2(1.0f, 0.0f), glm::vec2(1.0f, 1.0f), glm::vec2(0.0f, 1.0f)})
    screen.mesh.vertices.push_back(StaticVertex{{4.0f, 0.3f + 2.0f * c.y, 1.0f + 3.0f * c.x}, normal, albedo, glm::vec2(3.0f * c.x, 2.0f * (1.0f - c.y))});
  screen.mesh.indices = {0, 1, 2, 0, 2, 3};
  constexpr int kSide = 64, kPitch = 16, kBar = 4;
  TextureImage lattice{"lattice", kSide, kSide, {}};
  for (int row = 0; row < kSide; ++row)
    for (int column = 0; column < kSide; ++column) {
      const bool bar = row % kPitch < kBar || column % kPitch < kBar;
      lattice.rgba.insert(lattice.rgba.end(), {255, 255, 255, static_cast<std::uint8_t>(bar ? 255 : 0)});
    }
  Material material;
  material.name = "lattice";
  material.alphaMode = AlphaMode::Mask;
  material.baseColorTexture = static_cast<int>(scene.textures.size());
  scene.textures.push_back(std::move(lattice));
  scene.materials.push_back(std::move(material));
  scene.staticMeshes.push_back(std::move(screen));
}

CameraPath makeCameraPath() {
  auto key = [](double t, glm::vec3 eye, glm::vec3 target, float fovDegrees) {
    return CameraKey{t, CameraPose{eye, target, glm::radians(fovDegrees)}};
  };
  // Wide view, a swoop down to the walker, a close-up of its feet and shadow (t = 10..14), then
  // back out over the colonnade.
  return CameraPath({
      key(0.0, {17.0f, 10.0f, 21.0f}, {0.0f, 0.5f, 0.0f}, 50.0f),
      key(5.0, {8.0f, 4.5f, 13.0f}, {-1.0f, 0.5f, 1.5f}, 50.0f),
      key(10.0, {-0.8f, 1.3f, 5.4f}, {-2.6f, 0.4f, 3.2f}, 50.0f),
      key(12.0, {-0.9f, 1.1f, 4.6f}, {-2.8f, 0.3f, 2.4f}, 50.0f),
      key(14.0, {-1.2f, 1.3f, 4.2f}, {-2.7f, 0.4f, 1.3f}, 50.0f),
      key(19.0, {-12.0f, 7.0f, 12.0f}, {0.0f, 1.0f, -1.0f}, 50.0f),
      key(kLoopSeconds, {17.0f, 10.0f, 21.0f}, {0.0f, 0.5f, 0.0f}, 50.0f),
  });
}

}  // namespace

Scene makeDefaultScene(const BuiltinSceneOptions& options) {
  Scene scene;
  scene.name = "default";
  const int copies = std::max(1, options.copies);

  StaticMeshSet block{"architecture", makeArchitectureBlock(), blockPlacements(copies)};
  const Aabb covered = block.bounds();
  StaticMeshSet ground{"ground", {}, {glm::mat4(1.0f)}};
  const float margin = 12.0f, tile = 2.0f;
  const glm::vec2 gmin = glm::floor((glm::vec2(covered.min.x, covered.min.z) - margin) / tile) * tile;
  const glm::vec2 gmax = glm::ceil((glm::vec2(covered.max.x, covered.max.z) + margin) / tile) * tile;
  const glm::ivec2 tiles = glm::ivec2((gmax - gmin) / tile);
  shapes::addTiledGround(ground.mesh, gmin, gmax, tiles.x, tiles.y, {0.55f, 0.52f, 0.47f}, {0.62f, 0.60f, 0.55f});
  scene.staticMeshes.push_back(std::move(ground));
  scene.staticMeshes.push_back(std::move(block));
  if (options.cutout) addLatticeScreen(scene);

  const double walkSpeed = glm::two_pi<double>() * kWalkRadius / kLoopSeconds;
  scene.characters.push_back(makeWalkerCharacter(walkerPlacement, walkSpeed));
  scene.cameraPath = makeCameraPath();
  scene.lights = defaultSceneLamps(options.lamps);

  // A low sun (about 30 degrees up) so columns, bars and the walker cast long shadows.
  scene.sun.type = LightType::Sun;
  scene.sun.wsDirection = glm::normalize(glm::vec3(-0.75f, -0.5f, 0.35f));
  scene.sun.color = {1.0f, 0.95f, 0.85f};
  scene.sun.intensity = options.lamps > 0 ? 0.5f : 2.2f;  // dusk when the lamps are lit
  // A spot light above the plaza, aimed at the walker's lap.
  scene.spot.type = LightType::Spot;
  scene.spot.wsPosition = {4.0f, 9.0f, 9.0f};
  scene.spot.wsDirection = glm::normalize(glm::vec3(-1.0f, 0.0f, 1.5f) - scene.spot.wsPosition);
  scene.spot.innerHalfAngle = 0.50f;
  scene.spot.outerHalfAngle = 0.62f;
  scene.spot.color = {1.0f, 0.9f, 0.75f};
  scene.spot.intensity = 1.8f;
  // A lamp among the columns, 3.2 m up just in front of the colonnade: the columns' shadows fan
  // out across the plaza, and the walker's fall away from it.
  scene.point.type = LightType::Point;
  scene.point.wsPosition = {0.0f, 3.2f, -4.6f};
  scene.point.color = {1.0f, 0.85f, 0.65f};
  scene.point.intensity = 2.0f;
  scene.finalize();
  return scene;
}

}  // namespace shadowfit
