// The lamps' public API (shadowfit/shadow_atlas.hpp) against the testbed's own use of the same
// library code: the slots an engine gets on a frame are the testbed's on that frame, lamps keep
// their ids, and the shadowed set follows the documented rule.
#include "lamps/lamp_layout.hpp"
#include "lamps/lamp_shadows.hpp"
#include "render/renderer.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <shadowfit/shadow_atlas.hpp>
#include <shadowfit/shadow_atlas_probe.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace shadowfit {
namespace {

ShadowAtlas::Frame atlasFrame(const Renderer& renderer) {
  return {renderer.camera().clipFromWorld, renderer.camera().wsEye, renderer.frame().wsBounds};
}

TEST(ShadowAtlas, AnEngineGetsTheTestbedsSlotsOnTheSameFrame) {
  test::glContext();
  BuiltinSceneOptions options;
  options.lamps = 16;
  const Scene scene = makeDefaultScene(options);
  for (const char* rule : {"fit-atlas@4096", "fit-atlas@1024+cache", "atlas@4096+cache", "per-light@256"}) {
    SCOPED_TRACE(rule);
    RenderSettings settings = test::smallFrame(FitTechnique::SceneBounds, 320, 180, 256);
    settings.lamps = *parseLampShadows(rule);
    Renderer renderer(scene, settings);
    renderer.render(3.0);
    const LampLayout& testbed = renderer.lampShadows()->layout();
    ASSERT_GT(testbed.slots.size(), 10u);

    ShadowAtlas atlas(settings.lamps);
    for (const Light& lamp : renderer.lampShadows()->lamps()) atlas.addLamp(lamp);
    atlas.beginFrame(atlasFrame(renderer));
    atlas.fit(renderer.cameraDepthTexture(), 320, 180);
    int passes = 0;
    atlas.drawCasters(CasterStage::Shadow, [&](const LampCasterPass& pass) {
      EXPECT_GT(pass.reach, 0.0f);
      ++passes;
    });
    // Static and moving per slot; fit-atlas draws every face the camera may see (a face it gave no
    // slot clips all).
    const int perSlot = 2 * static_cast<int>(testbed.slots.size());
    if (settings.lamps.rule == LampShadowRule::FitAtlas) EXPECT_GE(passes, perSlot);
    else EXPECT_EQ(passes, perSlot);
    const std::vector<probe::LampSlotRead> engine = probe::readLampSlots(atlas);
    ASSERT_EQ(engine.size(), testbed.slots.size());
    for (std::size_t i = 0; i < engine.size(); ++i) {
      const LampSlot& t = testbed.slots[i];
      EXPECT_EQ(engine[i].lamp, static_cast<LampId>(t.lamp));  // ids given in order: 0..15
      EXPECT_EQ(engine[i].face, t.face);
      EXPECT_EQ(engine[i].layer, t.layer);
      EXPECT_EQ(engine[i].x, t.x);
      EXPECT_EQ(engine[i].y, t.y);
      EXPECT_EQ(engine[i].size, t.size);
    }
  }
}

Light pointLamp(glm::vec3 at, float range) {
  Light lamp;
  lamp.type = LightType::Point;
  lamp.wsPosition = at;
  lamp.range = range;
  return lamp;
}

TEST(ShadowAtlas, LampsKeepTheirIdsAndTheLampsCoveringTheMostAreShadowed) {
  test::glContext();
  ShadowAtlas atlas(*parseLampShadows("atlas@2048"));
  // 280 lamps along the view axis, the nearest covering the most (those past the far plane none);
  // 16 more behind the camera: 296 in all.
  std::vector<LampId> ahead, behind;
  for (int i = 0; i < 280; ++i) ahead.push_back(atlas.addLamp(pointLamp({0.0f, 0.0f, -2.0f - 0.5f * static_cast<float>(i)}, 1.0f)));
  for (int i = 0; i < 16; ++i) behind.push_back(atlas.addLamp(pointLamp({0.0f, 0.0f, 10.0f + static_cast<float>(i)}, 1.0f)));
  EXPECT_EQ(atlas.lampCount(), 296u);
  Aabb bounds;
  bounds.extend(glm::vec3(-50.0f));
  bounds.extend(glm::vec3(50.0f));
  const glm::mat4 camera = glm::perspectiveRH_ZO(glm::radians(60.0f), 1.0f, 0.1f, 100.0f) *
                           glm::lookAtRH(glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f), glm::vec3(0.0f, 1.0f, 0.0f));
  atlas.beginFrame({camera, glm::vec3(0.0f), bounds});
  int shadowed = 0;
  for (std::size_t i = 0; i < ahead.size(); ++i) {
    const int index = atlas.shaderIndex(ahead[i]);
    EXPECT_EQ(index >= 0, i < 64) << "lamp " << i;
    if (index >= 0) {
      EXPECT_EQ(index, shadowed++);  // in id order
    }
  }
  for (LampId id : behind) EXPECT_EQ(atlas.shaderIndex(id), -1);

  // Removing the nearest lets the 65th in; every other lamp keeps its id.
  atlas.removeLamp(ahead[0]);
  atlas.beginFrame({camera, glm::vec3(0.0f), bounds});
  EXPECT_EQ(atlas.shaderIndex(ahead[0]), -1);
  EXPECT_EQ(atlas.shaderIndex(ahead[1]), 0);
  EXPECT_EQ(atlas.shaderIndex(ahead[64]), 63);
  atlas.updateLamp(ahead[64], pointLamp({0.0f, 0.0f, 50.0f}, 1.0f));  // moved behind the camera
  atlas.beginFrame({camera, glm::vec3(0.0f), bounds});
  EXPECT_EQ(atlas.shaderIndex(ahead[64]), -1);
  EXPECT_EQ(atlas.shaderIndex(ahead[65]), 63);

  Light sun;
  EXPECT_THROW(atlas.addLamp(sun), std::invalid_argument);
  EXPECT_THROW(atlas.updateLamp(ahead[1], sun), std::invalid_argument);
  EXPECT_THROW(atlas.removeLamp(ahead[0]), std::invalid_argument);  // gone already
  Light broken = pointLamp({0.0f, std::nanf(""), 0.0f}, 1.0f);
  EXPECT_THROW(atlas.addLamp(broken), std::invalid_argument);
  broken = pointLamp({0.0f, 0.0f, 0.0f}, -1.0f);
  EXPECT_THROW(atlas.updateLamp(ahead[1], broken), std::invalid_argument);
  broken.type = LightType::Spot;
  broken.range = 5.0f;
  broken.wsDirection = glm::vec3(0.0f);
  EXPECT_THROW(atlas.addLamp(broken), std::invalid_argument);
  LampShadowSettings bad = *parseLampShadows("atlas@2048");
  bad.resolution = 5000;
  EXPECT_THROW(ShadowAtlas{bad}, std::invalid_argument);
}

TEST(ShadowAtlas, NoLampsAndNoBoundsStayFinite) {
  test::glContext();
  ShadowAtlas atlas(*parseLampShadows("fit-atlas@1024+shadowed"));
  const glm::mat4 camera = glm::perspectiveRH_ZO(glm::radians(60.0f), 1.0f, 0.1f, 100.0f);
  atlas.beginFrame({camera, glm::vec3(0.0f), Aabb{}});
  atlas.drawCasters(CasterStage::Coarse, [](const LampCasterPass&) { ADD_FAILURE() << "no lamp, no pass"; });
  const LampId id = atlas.addLamp(pointLamp({0.0f, 0.0f, -3.0f}, 0.0f));  // unbounded, no scene bounds
  atlas.beginFrame({camera, glm::vec3(0.0f), Aabb{}});
  EXPECT_EQ(atlas.shaderIndex(id), 0);
  EXPECT_TRUE(probe::readLampSlots(atlas).empty());  // no fit yet: no slot
}

}  // namespace
}  // namespace shadowfit
