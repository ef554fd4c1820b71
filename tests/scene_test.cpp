// The built-in scenes: determined by t, the triangle-count knob, and the camera path.
#include "scene/builtin_scenes.hpp"

#include <gtest/gtest.h>

namespace shadowfit {
namespace {

TEST(DefaultScene, HasTheThesisIngredients) {
  const Scene scene = makeDefaultScene();
  EXPECT_EQ(scene.sun.type, LightType::Sun);
  EXPECT_EQ(scene.spot.type, LightType::Spot);
  EXPECT_EQ(scene.characters.size(), 1u);
  EXPECT_GE(scene.triangleCount(), 40000u);
  EXPECT_LE(scene.triangleCount(), 60000u);
  // The sun is low (long shadows): between 15 and 45 degrees above the horizon.
  const float elevation = glm::degrees(std::asin(-scene.sun.wsDirection.y));
  EXPECT_GT(elevation, 15.0f);
  EXPECT_LT(elevation, 45.0f);
}

TEST(DefaultScene, CopiesScaleTrianglesToAMillion) {
  const std::size_t one = makeDefaultScene({1}).triangleCount();
  const std::size_t many = makeDefaultScene({22}).triangleCount();
  EXPECT_GT(many, 900000u);
  EXPECT_LT(many, 1100000u);
  EXPECT_GT(many, 18 * one);
}

TEST(DefaultScene, EvaluateIsAFunctionOfTime) {
  const Scene a = makeDefaultScene(), b = makeDefaultScene();
  const SceneFrame fa = a.evaluate(7.25), fb = b.evaluate(7.25);
  EXPECT_EQ(fa.camera.wsEye, fb.camera.wsEye);
  ASSERT_EQ(fa.skinMatrices.size(), fb.skinMatrices.size());
  EXPECT_EQ(fa.skinMatrices[0], fb.skinMatrices[0]);
  EXPECT_NE(a.evaluate(7.5).skinMatrices[0], fa.skinMatrices[0]);
}

TEST(DefaultScene, CameraPathClosesInOnTheWalkerAndPullsBack) {
  const Scene scene = makeDefaultScene();
  auto distanceToWalker = [&](double t) {
    const SceneFrame frame = scene.evaluate(t);
    const glm::vec3 walker(frame.skinMatrices[0][0][3]);  // hips joint origin (bind pose translates)
    return glm::length(frame.camera.wsEye - glm::vec3(walker.x, 0.0f, walker.z));
  };
  EXPECT_GT(distanceToWalker(0.0), 15.0f);  // wide view
  EXPECT_LT(distanceToWalker(12.0), 4.0f);  // close-up
}

TEST(CameraPath, PassesThroughKeysAndLoops) {
  const CameraPath path({{0.0, {{0, 1, 0}, {0, 0, 0}, 1.0f}},
                         {1.0, {{4, 1, 0}, {0, 0, 0}, 1.0f}},
                         {2.0, {{4, 1, 4}, {0, 0, 0}, 1.0f}},
                         {3.0, {{0, 1, 0}, {0, 0, 0}, 1.0f}}});
  EXPECT_EQ(path.evaluate(1.0).wsEye, glm::vec3(4, 1, 0));
  EXPECT_EQ(path.evaluate(2.0).wsEye, glm::vec3(4, 1, 4));
  const glm::vec3 a = path.evaluate(0.4).wsEye, b = path.evaluate(3.4).wsEye;
  EXPECT_NEAR(glm::length(a - b), 0.0f, 1e-5f);
  EXPECT_THROW(CameraPath({{0.0, {}}, {0.0, {}}}), std::invalid_argument);
}

}  // namespace
}  // namespace shadowfit
