#include "scene/serpent_character.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>
#include <functional>

namespace shadowfit {
namespace {

constexpr int kRingPoints = 8;
constexpr float kScale = 1.3f;  // the spine and radii below are of a creature 2 m tall

// The spine in the bind pose (model space): a tail on the ground, a rise, a neck and a head.
const glm::vec3 kSpine[] = {{0.0f, 0.18f, -2.2f}, {0.0f, 0.2f, -1.6f}, {0.0f, 0.22f, -1.0f}, {0.0f, 0.24f, -0.45f},
                            {0.0f, 0.5f, -0.05f}, {0.0f, 0.95f, 0.05f}, {0.0f, 1.35f, 0.0f},  {0.0f, 1.7f, -0.05f},
                            {0.0f, 1.95f, 0.05f}, {0.0f, 2.0f, 0.35f},  {0.0f, 1.97f, 0.62f}};
constexpr int kJoints = static_cast<int>(sizeof(kSpine) / sizeof(kSpine[0]));
// The body's radius at each joint: a thin tail, a thick body, a neck and a broad, flat head.
constexpr float kRadius[kJoints] = {0.05f, 0.11f, 0.17f, 0.2f, 0.21f, 0.2f, 0.17f, 0.14f, 0.16f, 0.19f, 0.1f};
constexpr float kFlatten[kJoints] = {1.0f, 1.0f, 0.9f, 0.9f, 1.0f, 1.0f, 1.0f, 1.0f, 0.75f, 0.6f, 0.55f};

glm::vec3 spineAt(int j) { return kScale * kSpine[j]; }

// The spine's skeleton: a chain of joints along kSpine.
Skeleton spineSkeleton() {
  Skeleton s;
  int parent = -1;
  glm::vec3 previous(0.0f);
  for (int j = 0; j < kJoints; ++j) {
    parent = s.addJoint("spine" + std::to_string(j), parent, spineAt(j) - previous);
    previous = spineAt(j);
  }
  s.finalizeBindPose();
  return s;
}

const glm::vec3 kScales(0.25f, 0.42f, 0.16f), kBelly(0.78f, 0.72f, 0.52f);

// Adds the body's rings to the mesh and returns where each starts.
std::vector<int> addRings(Character& c) {
  const glm::vec3 scales = kScales, belly = kBelly;
  // Rings around the spine: three per segment, each in the plane across the spine's direction
  // there, bound to the segment's joint and blended toward the next one along it.
  constexpr int kPerSegment = 3;
  std::vector<int> ringStarts;
  for (int j = 0; j + 1 < kJoints; ++j)
    for (int k = 0; k < kPerSegment; ++k) {
      if (j == 0 && k == 0) continue;  // the tail's cap holds the first ring's place
      const float s01 = static_cast<float>(k) / kPerSegment;
      const glm::vec3 a = spineAt(j), b = spineAt(j + 1);
      const glm::vec3 centre = glm::mix(a, b, s01);
      const glm::vec3 before = j > 0 ? a - spineAt(j - 1) : b - a;
      const glm::vec3 along = glm::normalize(k == 0 ? glm::normalize(before) + glm::normalize(b - a) : b - a);
      // The ring's frame: `side` level (model x), `up` across the body.
      const glm::vec3 side(1.0f, 0.0f, 0.0f);
      const glm::vec3 up = glm::normalize(glm::cross(along, side));
      const float radius = kScale * glm::mix(kRadius[j], kRadius[j + 1], s01);
      const float flatten = glm::mix(kFlatten[j], kFlatten[j + 1], s01);
      ringStarts.push_back(static_cast<int>(c.mesh.vertices.size()));
      for (int p = 0; p < kRingPoints; ++p) {
        const float angle = glm::two_pi<float>() * static_cast<float>(p) / kRingPoints;
        const glm::vec3 offset = radius * (std::cos(angle) * side + flatten * std::sin(angle) * up);
        SkinnedVertex v{};
        v.position = centre + offset;
        // The belly (facing away from `up`) pale, the back scaled in bands.
        const float band = 0.5f + 0.5f * std::cos(6.0f * static_cast<float>(j * kPerSegment + k) / kPerSegment);
        v.albedo = std::sin(angle) < -0.3f ? belly : glm::mix(scales, scales * 0.55f, band);
        v.joints = glm::u16vec4(static_cast<std::uint16_t>(j), static_cast<std::uint16_t>(j + 1), 0, 0);
        v.weights = glm::vec4(1.0f - s01, s01, 0.0f, 0.0f);
        c.mesh.vertices.push_back(v);
      }
    }
  return ringStarts;
}

// The cage's quads: along the body between rings, and each end a centre point with a cap.
std::vector<std::array<std::uint32_t, 4>> bodyQuads(Character& c, const std::vector<int>& ringStarts) {
  const glm::vec3 scales = kScales;
  // Each end: a centre point and a cap of four quads over the last ring, (2 x 2 grid: the ring's
  // even points are the grid's corners).
  auto addCentre = [&](const glm::vec3& at, int joint, const glm::vec3& albedo) {
    SkinnedVertex v{};
    v.position = at;
    v.albedo = albedo;
    v.joints = glm::u16vec4(static_cast<std::uint16_t>(joint), 0, 0, 0);
    v.weights = glm::vec4(1.0f, 0.0f, 0.0f, 0.0f);
    c.mesh.vertices.push_back(v);
    return static_cast<std::uint32_t>(c.mesh.vertices.size() - 1);
  };
  const std::uint32_t tail = addCentre(spineAt(0), 0, scales);
  const std::uint32_t snout = addCentre(spineAt(kJoints - 1) + kScale * glm::vec3(0.0f, -0.01f, 0.06f), kJoints - 2, scales);

  std::vector<std::array<std::uint32_t, 4>> quads;
  auto at = [&](std::size_t ring, int p) {
    return static_cast<std::uint32_t>(ringStarts[ring] + (p + kRingPoints) % kRingPoints);
  };
  // Along the body (rings run head-ward); counter-clockwise seen from outside.
  for (std::size_t r = 0; r + 1 < ringStarts.size(); ++r)
    for (int p = 0; p < kRingPoints; ++p) quads.push_back({at(r, p), at(r, p + 1), at(r + 1, p + 1), at(r + 1, p)});
  const std::size_t last = ringStarts.size() - 1;
  for (int p = 0; p < kRingPoints; p += 2) {
    quads.push_back({tail, at(0, p + 2), at(0, p + 1), at(0, p)});
    quads.push_back({snout, at(last, p), at(last, p + 1), at(last, p + 2)});
  }
  return quads;
}

// A travelling wave down the body: the neck sways side to side, the head nods and turns.
std::function<std::vector<JointPose>(double)> serpentMotion(const Skeleton& s) {
  const std::vector<JointPose> rest = s.restPose();
  auto pose = [=](double t) {
    std::vector<JointPose> p = rest;
    const float w = static_cast<float>(glm::two_pi<double>() * t / 6.0);
    for (int j = 1; j < kJoints - 1; ++j) {
      const float phase = w - 0.7f * static_cast<float>(j);
      // Along the ground the body slithers about the vertical; upright it sways sideways.
      p[static_cast<std::size_t>(j)].rotation = j < 4 ? aroundY(0.12f * std::sin(phase))
                                                      : aroundZ(0.16f * std::sin(phase)) * aroundX(0.05f * std::cos(phase));
    }
    p[kJoints - 3].rotation = aroundX(0.18f * std::sin(0.5f * w)) * p[kJoints - 3].rotation;
    return p;
  };
  return pose;
}

}  // namespace

Character makeSerpentCharacter(const glm::mat4& worldFromModel) {
  Character c;
  c.name = "serpent";
  const Skeleton s = spineSkeleton();
  const std::vector<int> ringStarts = addRings(c);
  setControlCage(c, bodyQuads(c, ringStarts));
  const auto pose = serpentMotion(s);
  for (const Joint& joint : s.joints()) c.jointNames.push_back(joint.name);
  c.skinMatrices = [s, pose, worldFromModel](double t) { return s.skinMatrices(pose(t), worldFromModel); };
  return c;
}

}  // namespace shadowfit
