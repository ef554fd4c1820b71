// The built-in atrium (see builtin_scenes.hpp): an enclosed two-storey arcade around a courtyard
// open to the sky, where nearly every visible pixel receives shadow. Units are metres, y is up;
// the courtyard's long axis is z.
#include "scene/builtin_scenes.hpp"

#include "scene/shapes.hpp"
#include "scene/walker_character.hpp"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdint>

namespace shadowfit {
namespace {

constexpr float kCourtHalfX = 5.0f, kCourtHalfZ = 15.0f;  // the courtyard, open to the sky
constexpr float kArcadeDepth = 4.0f;                      // the covered gallery around it
constexpr float kOuterX = kCourtHalfX + kArcadeDepth, kOuterZ = kCourtHalfZ + kArcadeDepth;
constexpr float kStorey = 4.5f, kSlab = 0.3f;             // each storey's height, its floor's thickness
constexpr float kRoofY = 2.0f * kStorey;
constexpr double kLoopSeconds = 24.0;                     // camera path and the walker's lap
constexpr float kLeafTile = 0.5f;                          // metres of foliage per leaf texture
const glm::vec3 kStone(0.70f, 0.66f, 0.58f), kPlaster(0.80f, 0.76f, 0.68f), kClay(0.62f, 0.36f, 0.24f);

glm::mat4 at(const glm::vec3& p) { return glm::translate(glm::mat4(1.0f), p); }

// The ground storey's arcade: bays of semicircular arches on piers along the courtyard's edge,
// the long sides (x = +-5) in ten bays of 3 m, the short sides (z = +-15) in four of 2.5 m.
void addArcades(StaticMesh& m) {
  const glm::mat4 alongZ = glm::rotate(glm::mat4(1.0f), glm::half_pi<float>(), glm::vec3(0, 1, 0));
  for (const float side : {-1.0f, 1.0f}) {
    for (int bay = 0; bay < 10; ++bay) {
      const float z = -kCourtHalfZ + 1.5f + 3.0f * static_cast<float>(bay);
      shapes::addArch(m, at({side * kCourtHalfX, 0.0f, z}) * alongZ, 2.4f, 2.9f, 0.3f, 0.5f, 24, kStone);
    }
    for (int bay = 0; bay < 4; ++bay) {
      const float x = -kCourtHalfX + 1.25f + 2.5f * static_cast<float>(bay);
      shapes::addArch(m, at({x, 0.0f, side * kCourtHalfZ}), 1.9f, 2.9f, 0.3f, 0.5f, 24, kStone);
    }
    // The beam over the arches, under the gallery's floor.
    shapes::addBox(m, at({side * kCourtHalfX, kStorey - 0.1f, 0.0f}), {0.5f, 0.2f, 2.0f * kCourtHalfZ + 0.5f}, kStone);
    shapes::addBox(m, at({0.0f, kStorey - 0.1f, side * kCourtHalfZ}), {2.0f * kCourtHalfX, 0.2f, 0.5f}, kStone);
  }
}

// The upper storey's front: a balustrade on the gallery's edge and slender columns under the roof
// at every pier of the arcade below.
void addUpperGallery(StaticMesh& m) {
  const float floorTop = kStorey + kSlab;
  for (const float side : {-1.0f, 1.0f}) {
    shapes::addBox(m, at({side * kCourtHalfX, floorTop + 0.5f, 0.0f}), {0.2f, 1.0f, 2.0f * kCourtHalfZ}, kPlaster);
    shapes::addBox(m, at({0.0f, floorTop + 0.5f, side * kCourtHalfZ}), {2.0f * kCourtHalfX, 1.0f, 0.2f}, kPlaster);
    for (int i = 0; i <= 10; ++i) {
      const float z = -kCourtHalfZ + 3.0f * static_cast<float>(i);
      shapes::addTube(m, {side * kCourtHalfX, floorTop, z}, {side * kCourtHalfX, kRoofY, z}, 0.18f, 0.15f, 16, 2, kStone);
    }
    for (int i = 1; i < 4; ++i) {
      const float x = -kCourtHalfX + 2.5f * static_cast<float>(i);
      shapes::addTube(m, {x, floorTop, side * kCourtHalfZ}, {x, kRoofY, side * kCourtHalfZ}, 0.18f, 0.15f, 16, 2, kStone);
    }
  }
}

// A ring over the galleries, between the courtyard's edge and the outer walls, at height `y`.
void addRing(StaticMesh& m, float y, float thickness, const glm::vec3& albedo) {
  for (const float side : {-1.0f, 1.0f}) {
    shapes::addBox(m, at({side * (kCourtHalfX + 0.5f * kArcadeDepth), y, 0.0f}), {kArcadeDepth, thickness, 2.0f * kOuterZ}, albedo);
    shapes::addBox(m, at({0.0f, y, side * (kCourtHalfZ + 0.5f * kArcadeDepth)}), {2.0f * kCourtHalfX, thickness, kArcadeDepth}, albedo);
  }
}

// Walls, the gallery floor, the roof, the arcades and the pots the plants stand in.
StaticMesh makeStructure() {
  StaticMesh m;
  for (const float side : {-1.0f, 1.0f}) {
    shapes::addBox(m, at({side * (kOuterX + 0.2f), 0.5f * kRoofY, 0.0f}), {0.4f, kRoofY, 2.0f * kOuterZ + 0.8f}, kPlaster);
    shapes::addBox(m, at({0.0f, 0.5f * kRoofY, side * (kOuterZ + 0.2f)}), {2.0f * kOuterX, kRoofY, 0.4f}, kPlaster);
  }
  addRing(m, kStorey + 0.5f * kSlab, kSlab, kStone);
  addRing(m, kRoofY + 0.15f, 0.3f, kStone);
  addArcades(m);
  addUpperGallery(m);
  for (const float x : {-2.5f, 2.5f})
    for (const float z : {-9.0f, 0.0f, 9.0f}) shapes::addTube(m, {x, 0.0f, z}, {x, 0.6f, z}, 0.32f, 0.42f, 24, 2, kClay);
  return m;
}

// Cloth banners in every other bay of the long arcades, hung in the arches' plane: thin,
// double-sided, pleated in twelve folds (the sun grazes them nearly edge-on).
StaticMesh makeBanners() {
  StaticMesh m;
  const glm::vec3 cloth(0.55f, 0.10f, 0.12f);
  constexpr int kFolds = 12, kRows = 6;
  const float width = 1.6f, top = 3.6f, bottom = 1.0f;
  for (const float side : {-1.0f, 1.0f})
    for (int bay = 1; bay < 10; bay += 2) {
      const float zc = -kCourtHalfZ + 1.5f + 3.0f * static_cast<float>(bay);
      auto point = [&](int column, int row) {
        const float u = static_cast<float>(column) / kFolds, v = static_cast<float>(row) / kRows;
        const float fold = (column % 2 == 0 ? -0.05f : 0.05f) * (0.4f + 0.6f * v);  // deeper toward the hem
        return glm::vec3(side * kCourtHalfX + fold, top + (bottom - top) * v, zc - 0.5f * width + width * u);
      };
      for (int row = 0; row < kRows; ++row)
        for (int column = 0; column < kFolds; ++column)
          shapes::addQuad(m, point(column, row + 1), point(column + 1, row + 1), point(column + 1, row), point(column, row), cloth);
    }
  return m;
}

// Leaves: a 256 x 256 alpha of overlapping elliptic leaves (about half covered, 12-24 texels
// long: 2.5-5 cm at kLeafTile), tiling, the same every run (a fixed linear congruential sequence).
TextureImage makeLeafTexture() {
  constexpr int kSide = 256;
  TextureImage image{"leaves", kSide, kSide, std::vector<std::uint8_t>(static_cast<std::size_t>(kSide) * kSide * 4, 0)};
  std::uint32_t state = 12345u;
  auto next = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  };
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) image.rgba[i] = 60, image.rgba[i + 1] = 120, image.rgba[i + 2] = 50;
  for (int leaf = 0; leaf < 420; ++leaf) {
    const glm::vec2 c(next() * kSide, next() * kSide);
    const float length = 6.0f + 6.0f * next(), width = 0.45f * length, angle = glm::two_pi<float>() * next();
    const glm::vec2 along(std::cos(angle), std::sin(angle)), across(-along.y, along.x);
    for (int dy = -13; dy <= 13; ++dy)
      for (int dx = -13; dx <= 13; ++dx) {
        const glm::vec2 d(static_cast<float>(dx), static_cast<float>(dy));
        const float a = glm::dot(d, along) / length, b = glm::dot(d, across) / width;
        if (a * a + b * b > 1.0f) continue;
        const int x = (static_cast<int>(c.x) + dx + kSide) % kSide, y = (static_cast<int>(c.y) + dy + kSide) % kSide;  // tiles
        image.rgba[(static_cast<std::size_t>(y) * kSide + static_cast<std::size_t>(x)) * 4 + 3] = 255;
      }
  }
  return image;
}

// Alpha-tested foliage: ivy climbing the courtyard faces of every third pier and over the
// balustrade above it, and a plant of three crossed quads in each pot.
StaticMesh makeFoliage() {
  StaticMesh m;
  const glm::vec3 green(1.0f);
  for (const float side : {-1.0f, 1.0f})
    for (int pier = 1; pier < 10; pier += 3) {
      const float z = -kCourtHalfZ + 3.0f * static_cast<float>(pier), x = side * (kCourtHalfX - 0.3f);
      const float h0 = 0.0f, h1 = kStorey + kSlab + 1.1f, w = 0.45f;
      // Facing the courtyard (-x on the +x side): a, b, c, d counter-clockwise seen from there.
      const glm::vec3 a(x, h0, z - side * w), b(x, h0, z + side * w), c(x, h1, z + side * w), d(x, h1, z - side * w);
      shapes::addQuad(m, a, b, c, d, green, {0.0f, 0.0f, 2.0f * w / kLeafTile, (h1 - h0) / kLeafTile});
    }
  for (const float x : {-2.5f, 2.5f})
    for (const float z : {-9.0f, 0.0f, 9.0f})
      for (int k = 0; k < 3; ++k) {
        const float angle = glm::pi<float>() * static_cast<float>(k) / 3.0f;
        const glm::vec3 r = 0.6f * glm::vec3(std::cos(angle), 0.0f, std::sin(angle)), base(x, 0.55f, z), up(0.0f, 1.3f, 0.0f);
        shapes::addQuad(m, base - r, base + r, base + r + up, base - r + up, green, {0.0f, 0.0f, 1.2f / kLeafTile, 1.3f / kLeafTile});
      }
  return m;
}

// Sixteen lamps: ten sconces 0.25 m off the long outer walls and two on the end walls (points,
// range 6 m), and four spots under the gallery's floor aimed through the arches at the
// courtyard's floor (range 9 m).
std::vector<Light> makeAtriumLamps() {
  std::vector<Light> lamps;
  auto point = [&](const glm::vec3& p) {
    Light l;
    l.type = LightType::Point;
    l.wsPosition = p;
    l.color = {1.0f, 0.78f, 0.52f};
    l.intensity = 6.0f;
    l.range = 6.0f;
    lamps.push_back(l);
  };
  for (const float side : {-1.0f, 1.0f})
    for (const float z : {-12.0f, -6.0f, 0.0f, 6.0f, 12.0f}) point({side * (kOuterX - 0.25f), 3.0f, z});
  for (const float side : {-1.0f, 1.0f}) point({0.0f, 3.0f, side * (kOuterZ - 0.25f)});
  for (const float sx : {-1.0f, 1.0f})
    for (const float sz : {-1.0f, 1.0f}) {
      Light l;
      l.type = LightType::Spot;
      l.wsPosition = {sx * (kCourtHalfX + 0.3f), 4.0f, sz * 13.5f};  // under the gallery's floor, behind a bay's arch
      l.wsDirection = glm::normalize(glm::vec3(sx * 1.0f, 0.0f, sz * 9.0f) - l.wsPosition);
      l.innerHalfAngle = glm::radians(25.0f);
      l.outerHalfAngle = glm::radians(35.0f);
      l.color = {0.9f, 0.92f, 1.0f};
      l.intensity = 10.0f;
      l.range = 9.0f;
      lamps.push_back(l);
    }
  return lamps;
}

// The walker's lap: an ellipse over the courtyard, 3 m across and 10 m along its long axis.
glm::mat4 walkerPlacement(double t) {
  const double angle = glm::two_pi<double>() * t / kLoopSeconds;
  const glm::vec3 position(3.0f * static_cast<float>(std::cos(angle)), 0.0f, 10.0f * static_cast<float>(std::sin(angle)));
  const glm::vec3 heading(-3.0f * static_cast<float>(std::sin(angle)), 0.0f, 10.0f * static_cast<float>(std::cos(angle)));
  return glm::rotate(at(position), std::atan2(heading.x, heading.z), glm::vec3(0, 1, 0));
}

CameraPath makeAtriumCameraPath() {
  auto key = [](double t, glm::vec3 eye, glm::vec3 target) { return CameraKey{t, CameraPose{eye, target, glm::radians(55.0f)}}; };
  // The deep view down the east arcade (t = 0), closer in along it, across the courtyard to the
  // walker, the gallery view from the upper storey (t = 15), high over the south end, and back.
  return CameraPath({
      key(0.0, {7.0f, 1.7f, -18.0f}, {6.4f, 1.4f, 18.0f}),
      key(6.0, {7.5f, 1.6f, -6.0f}, {4.0f, 0.8f, 4.0f}),
      key(10.0, {-3.5f, 2.0f, -8.0f}, {2.0f, 0.8f, 2.0f}),
      key(15.0, {-7.0f, 6.3f, 14.0f}, {2.0f, 3.5f, -8.0f}),
      key(20.0, {0.0f, 7.5f, -17.0f}, {0.0f, 1.0f, 0.0f}),
      key(kLoopSeconds, {7.0f, 1.7f, -18.0f}, {6.4f, 1.4f, 18.0f}),
  });
}

}  // namespace

Scene makeAtriumScene() {
  Scene scene;
  scene.name = "atrium";
  StaticMeshSet floor{"floor", {}, {glm::mat4(1.0f)}};
  shapes::addTiledGround(floor.mesh, {-kOuterX, -kOuterZ}, {kOuterX, kOuterZ}, 18, 38, {0.58f, 0.55f, 0.50f}, {0.66f, 0.63f, 0.57f});
  scene.staticMeshes.push_back(std::move(floor));
  scene.staticMeshes.push_back({"structure", makeStructure(), {glm::mat4(1.0f)}});
  scene.staticMeshes.push_back({"banners", makeBanners(), {glm::mat4(1.0f)}});
  Material leaves;
  leaves.name = "leaves";
  leaves.alphaMode = AlphaMode::Mask;
  leaves.baseColorTexture = 0;
  scene.textures.push_back(makeLeafTexture());
  scene.materials.push_back(std::move(leaves));
  scene.staticMeshes.push_back({"foliage", makeFoliage(), {glm::mat4(1.0f)}, 0});

  const double walkSpeed = glm::two_pi<double>() * std::sqrt(0.5 * (9.0 + 100.0)) / kLoopSeconds;  // the ellipse's mean
  scene.characters.push_back(makeWalkerCharacter(walkerPlacement, walkSpeed));
  scene.cameraPath = makeAtriumCameraPath();
  scene.lights = makeAtriumLamps();
  // The sun high and slightly off vertical (about 16 degrees): the courtyard lit, the galleries in
  // the shade of their floors, the banners and the arcades' faces grazed.
  scene.sun.type = LightType::Sun;
  scene.sun.wsDirection = glm::normalize(glm::vec3(0.25f, -1.0f, 0.15f));
  scene.sun.color = {1.0f, 0.96f, 0.88f};
  scene.sun.intensity = 1.2f;  // the courtyard's floor faces it: brighter would saturate
  // --light spot: from the north-west corner of the upper gallery down the courtyard.
  scene.spot.type = LightType::Spot;
  scene.spot.wsPosition = {-4.6f, 8.6f, 14.6f};
  scene.spot.wsDirection = glm::normalize(glm::vec3(1.5f, 0.0f, -4.0f) - scene.spot.wsPosition);
  scene.spot.innerHalfAngle = 0.55f;
  scene.spot.outerHalfAngle = 0.68f;
  scene.spot.intensity = 2.5f;
  // --light point: a lantern in the east arcade, among the arches and the banners.
  scene.point.type = LightType::Point;
  scene.point.wsPosition = {7.0f, 3.0f, -3.0f};
  scene.point.color = {1.0f, 0.85f, 0.65f};
  scene.point.intensity = 2.0f;
  scene.finalize();
  return scene;
}

}  // namespace shadowfit
