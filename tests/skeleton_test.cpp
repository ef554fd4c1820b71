// The bone hierarchy and CPU skinning (the mirror of shaders/common/skinning.glsl).
#include "scene/builtin_scenes.hpp"
#include "scene/skeleton.hpp"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

namespace shadowfit {
namespace {

Skeleton twoBoneChain() {
  Skeleton s;
  const int root = s.addJoint("root", -1, {0.0f, 0.0f, 0.0f});
  s.addJoint("tip", root, {0.0f, 1.0f, 0.0f});
  s.finalizeBindPose();
  return s;
}

SkinnedVertex vertexAt(const glm::vec3& p, glm::u16vec4 joints, glm::vec4 weights) {
  return SkinnedVertex{p, {1.0f, 0.0f, 0.0f}, glm::vec3(1.0f), joints, weights};
}

TEST(Skeleton, RestPoseSkinsToBindPose) {
  const Skeleton s = twoBoneChain();
  const std::vector<glm::mat4> skin = s.skinMatrices(s.restPose(), glm::mat4(1.0f));
  const SkinnedVertex v = vertexAt({0.3f, 1.5f, -0.2f}, {1, 0, 0, 0}, {0.7f, 0.3f, 0.0f, 0.0f});
  const glm::vec3 p = skinPosition(v, skin);
  EXPECT_NEAR(p.x, 0.3f, 1e-6f);
  EXPECT_NEAR(p.y, 1.5f, 1e-6f);
  EXPECT_NEAR(p.z, -0.2f, 1e-6f);
}

TEST(Skeleton, RotatingTheRootCarriesTheChildByHand) {
  const Skeleton s = twoBoneChain();
  std::vector<JointPose> pose = s.restPose();
  // Root turned 90 degrees about z: the +y bone now points along -x.
  pose[0].rotation = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 0, 1));
  const std::vector<glm::mat4> skin = s.skinMatrices(pose, glm::mat4(1.0f));
  const glm::vec3 tipBound = skinPosition(vertexAt({0.0f, 2.0f, 0.0f}, {1, 0, 0, 0}, {1, 0, 0, 0}), skin);
  EXPECT_NEAR(tipBound.x, -2.0f, 1e-5f);
  EXPECT_NEAR(tipBound.y, 0.0f, 1e-5f);
  // Weighted half and half between joints that agree here: same answer.
  const glm::vec3 blended = skinPosition(vertexAt({0.0f, 2.0f, 0.0f}, {0, 1, 0, 0}, {0.5f, 0.5f, 0, 0}), skin);
  EXPECT_NEAR(blended.x, -2.0f, 1e-5f);
  // Now bend only the tip by 90 degrees about z: a tip-bound vertex 1 above the tip joint swings
  // from (0, 2) to (-1, 1), and the half-weighted one lands halfway between (0, 2) and (-1, 1).
  pose = s.restPose();
  pose[1].rotation = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 0, 1));
  const std::vector<glm::mat4> bent = s.skinMatrices(pose, glm::mat4(1.0f));
  const glm::vec3 swung = skinPosition(vertexAt({0.0f, 2.0f, 0.0f}, {1, 0, 0, 0}, {1, 0, 0, 0}), bent);
  EXPECT_NEAR(swung.x, -1.0f, 1e-5f);
  EXPECT_NEAR(swung.y, 1.0f, 1e-5f);
  const glm::vec3 half = skinPosition(vertexAt({0.0f, 2.0f, 0.0f}, {0, 1, 0, 0}, {0.5f, 0.5f, 0, 0}), bent);
  EXPECT_NEAR(half.x, -0.5f, 1e-5f);
  EXPECT_NEAR(half.y, 1.5f, 1e-5f);
}

TEST(Skeleton, WalkerMovesAndStaysInsideItsConservativeBounds) {
  const Scene scene = makeDefaultScene();
  ASSERT_EQ(scene.characters.size(), 1u);
  const Character& walker = scene.characters.front();
  EXPECT_GE(walker.jointCount(), 10u);
  for (double t : {0.0, 0.37, 5.2, 12.0, 19.9}) {
    const std::vector<glm::mat4> skin = walker.skinMatrices(t);
    const Aabb bounds = skinnedBounds(walker.influenceBounds, skin);
    for (const SkinnedVertex& v : walker.mesh.vertices) {
      const glm::vec3 p = skinPosition(v, skin);
      for (int a = 0; a < 3; ++a) {
        ASSERT_GE(p[a], bounds.min[a] - 1e-4f) << "t " << t;
        ASSERT_LE(p[a], bounds.max[a] + 1e-4f) << "t " << t;
      }
    }
    EXPECT_NEAR(bounds.min.y, 0.0f, 0.1f) << "feet on the ground at t " << t;
  }
  // The limbs move relative to the body over a step, not only the whole figure.
  const std::vector<glm::mat4> a = walker.skinMatrices(0.0), b = walker.skinMatrices(0.4);
  const int thigh = walker.findJoint("thigh.l"), hips = walker.findJoint("hips");
  ASSERT_GE(thigh, 0);
  const glm::mat4 relA = glm::inverse(a[static_cast<std::size_t>(hips)]) * a[static_cast<std::size_t>(thigh)];
  const glm::mat4 relB = glm::inverse(b[static_cast<std::size_t>(hips)]) * b[static_cast<std::size_t>(thigh)];
  EXPECT_GT(glm::length(glm::vec3(relA[1]) - glm::vec3(relB[1])), 0.05f);
}

}  // namespace
}  // namespace shadowfit
