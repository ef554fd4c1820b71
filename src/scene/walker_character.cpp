#include "scene/walker_character.hpp"

#include "scene/shapes.hpp"

#include <glm/gtc/constants.hpp>

#include <cmath>

namespace shadowfit {
namespace {

// Turns a rigid part built in model space into skinned vertices bound to `joint`; vertices near
// the part's start (within `blend` of its length, measured along from->to) share weight with
// `parent` so the joint bends smoothly.
void addSkinnedPart(SkinnedMesh& out, const StaticMesh& part, int joint, int parent, const glm::vec3& from,
                    const glm::vec3& to, float blend) {
  const glm::vec3 axis = to - from;
  const float length2 = glm::dot(axis, axis);
  SkinnedMesh skinned;
  for (const StaticVertex& v : part.vertices) {
    float parentWeight = 0.0f;
    if (parent >= 0 && blend > 0.0f && length2 > 0.0f) {
      const float s = glm::dot(v.position - from, axis) / length2;
      parentWeight = s < blend ? 0.5f * (1.0f - std::max(s, 0.0f) / blend) : 0.0f;
    }
    SkinnedVertex sv{v.position, v.normal, v.albedo, glm::u16vec4(0), glm::vec4(0.0f)};
    sv.joints = glm::u16vec4(static_cast<std::uint16_t>(joint), static_cast<std::uint16_t>(std::max(parent, 0)), 0, 0);
    sv.weights = glm::vec4(1.0f - parentWeight, parentWeight, 0.0f, 0.0f);
    skinned.vertices.push_back(sv);
  }
  skinned.indices = part.indices;
  out.append(skinned);
}


// The walker's joints, by part.
struct WalkerJoints {
  int hips, spine, chest, neck, head, lArm, lFore, rArm, rFore, lThigh, lShin, lFoot, rThigh, rShin, rFoot;
};

WalkerJoints addWalkerJoints(Skeleton& s) {
  WalkerJoints w{};
  w.hips = s.addJoint("hips", -1, {0.0f, 0.95f, 0.0f});
  w.spine = s.addJoint("spine", w.hips, {0.0f, 0.12f, 0.0f});
  w.chest = s.addJoint("chest", w.spine, {0.0f, 0.25f, 0.0f});
  w.neck = s.addJoint("neck", w.chest, {0.0f, 0.22f, 0.0f});
  w.head = s.addJoint("head", w.neck, {0.0f, 0.10f, 0.0f});
  w.lArm = s.addJoint("upper_arm.l", w.chest, {0.21f, 0.18f, 0.0f});
  w.lFore = s.addJoint("forearm.l", w.lArm, {0.0f, -0.30f, 0.0f});
  w.rArm = s.addJoint("upper_arm.r", w.chest, {-0.21f, 0.18f, 0.0f});
  w.rFore = s.addJoint("forearm.r", w.rArm, {0.0f, -0.30f, 0.0f});
  w.lThigh = s.addJoint("thigh.l", w.hips, {0.10f, -0.04f, 0.0f});
  w.lShin = s.addJoint("shin.l", w.lThigh, {0.0f, -0.44f, 0.0f});
  w.lFoot = s.addJoint("foot.l", w.lShin, {0.0f, -0.42f, 0.0f});
  w.rThigh = s.addJoint("thigh.r", w.hips, {-0.10f, -0.04f, 0.0f});
  w.rShin = s.addJoint("shin.r", w.rThigh, {0.0f, -0.44f, 0.0f});
  w.rFoot = s.addJoint("foot.r", w.rShin, {0.0f, -0.42f, 0.0f});
  s.finalizeBindPose();
  return w;
}

// The body: tubes between the joints and a ball for the head, skinned to their joints.
void addWalkerBody(Character& c, const Skeleton& s, const WalkerJoints& w) {
  const auto [hips, spine, chest, neck, head, lArm, lFore, rArm, rFore, lThigh, lShin, lFoot, rThigh, rShin, rFoot] = w;
  // Joint positions in the bind pose (model space) to build the parts between.
  std::vector<glm::vec3> at(s.size());
  {
    const std::vector<glm::mat4> bind = s.worldTransforms(s.restPose(), glm::mat4(1.0f));
    for (std::size_t i = 0; i < s.size(); ++i) at[i] = glm::vec3(bind[i][3]);
  }
  const glm::vec3 skin(0.80f, 0.45f, 0.25f), cloth(0.20f, 0.35f, 0.60f), dark(0.15f, 0.12f, 0.10f);
  constexpr int kSeg = 24, kRings = 8;
  auto limb = [&](int joint, int parent, const glm::vec3& from, const glm::vec3& to, float r0, float r1,
                  const glm::vec3& albedo, float blend) {
    StaticMesh part;
    shapes::addTube(part, from, to, r0, r1, kSeg, kRings, albedo);
    addSkinnedPart(c.mesh, part, joint, parent, from, to, blend);
  };
  auto ball = [&](int joint, const glm::vec3& center, float radius, const glm::vec3& albedo) {
    StaticMesh part;
    shapes::addSphere(part, center, radius, 32, 16, albedo);
    addSkinnedPart(c.mesh, part, joint, -1, center, center, 0.0f);
  };
  const auto j = [&](int i) { return at[static_cast<std::size_t>(i)]; };
  limb(hips, -1, j(hips) + glm::vec3(0, -0.10f, 0), j(spine), 0.16f, 0.15f, cloth, 0.0f);
  limb(spine, hips, j(spine), j(chest), 0.15f, 0.17f, cloth, 0.3f);
  limb(chest, spine, j(chest), j(neck), 0.17f, 0.12f, cloth, 0.3f);
  limb(neck, chest, j(neck), j(head), 0.05f, 0.05f, skin, 0.3f);
  ball(head, j(head) + glm::vec3(0, 0.11f, 0.01f), 0.12f, skin);
  for (auto [arm, fore] : {std::pair{lArm, lFore}, std::pair{rArm, rFore}}) {
    limb(arm, chest, j(arm), j(fore), 0.055f, 0.045f, cloth, 0.2f);
    limb(fore, arm, j(fore), j(fore) + glm::vec3(0, -0.28f, 0), 0.045f, 0.035f, skin, 0.25f);
  }
  for (auto [thigh, shin, foot] : {std::tuple{lThigh, lShin, lFoot}, std::tuple{rThigh, rShin, rFoot}}) {
    limb(thigh, hips, j(thigh), j(shin), 0.08f, 0.06f, cloth, 0.15f);
    limb(shin, thigh, j(shin), j(foot), 0.06f, 0.045f, cloth, 0.25f);
    limb(foot, shin, j(foot) + glm::vec3(0, -0.01f, -0.05f), j(foot) + glm::vec3(0, -0.03f, 0.16f), 0.045f, 0.04f,
         dark, 0.0f);
  }
}

// Walk cycle: one stride (two steps) per 1.4 m walked.
std::function<std::vector<JointPose>(double)> walkCycle(const Skeleton& s, const WalkerJoints& w, double metersPerSecond) {
  const auto [hips, spine, chest, neck, head, lArm, lFore, rArm, rFore, lThigh, lShin, lFoot, rThigh, rShin, rFoot] = w;
  const double strideLength = 1.4;
  const std::vector<JointPose> rest = s.restPose();
  return [=](double t) {
    std::vector<JointPose> pose = rest;
    const float phase = static_cast<float>(glm::two_pi<double>() * std::fmod(t * metersPerSecond / strideLength, 1.0));
    const float swing = std::sin(phase);
    pose[hips].translation.y += 0.025f * std::abs(std::cos(phase));
    pose[hips].rotation = aroundY(0.08f * swing);
    pose[chest].rotation = aroundY(-0.14f * swing);
    pose[head].rotation = aroundX(0.05f * std::sin(2.0f * phase));
    pose[lThigh].rotation = aroundX(-0.45f * swing);
    pose[rThigh].rotation = aroundX(0.45f * swing);
    pose[lShin].rotation = aroundX(0.55f * std::max(0.0f, std::sin(phase + 1.4f)) + 0.05f);
    pose[rShin].rotation = aroundX(0.55f * std::max(0.0f, -std::sin(phase + 1.4f)) + 0.05f);
    pose[lFoot].rotation = aroundX(-0.2f * swing);
    pose[rFoot].rotation = aroundX(0.2f * swing);
    pose[lArm].rotation = aroundX(0.35f * swing) * aroundZ(0.08f);
    pose[rArm].rotation = aroundX(-0.35f * swing) * aroundZ(-0.08f);
    pose[lFore].rotation = aroundX(-0.35f + 0.15f * swing);
    pose[rFore].rotation = aroundX(-0.35f - 0.15f * swing);
    return pose;
  };
}

}  // namespace

Character makeWalkerCharacter(std::function<glm::mat4(double t)> path, double metersPerSecond) {
  Character c;
  c.name = "walker";
  Skeleton s;
  const WalkerJoints joints = addWalkerJoints(s);
  addWalkerBody(c, s, joints);
  const auto walkPose = walkCycle(s, joints, metersPerSecond);
  for (const Joint& joint : s.joints()) c.jointNames.push_back(joint.name);
  c.skinMatrices = [s, walkPose, path = std::move(path)](double t) { return s.skinMatrices(walkPose(t), path(t)); };
  return c;
}

}  // namespace shadowfit
