// The lamps' API alone (shadowfit/shadow_atlas.hpp, public headers and a context): every binding
// and uniform location it uses moves with LampShadowSettings::bindings, the passes run there, and
// nothing is left at the defaults.
#include "core_support.hpp"

#include <shadowfit/shadow_atlas.hpp>
#include <shadowfit/shadow_atlas_probe.hpp>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace shadowfit {
namespace {

GLint storageAt(unsigned binding) {
  GLint buffer = 0;
  glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, binding, &buffer);
  return buffer;
}

GLint arrayTextureOn(unsigned unit) {
  GLint texture = 0;
  glActiveTexture(GL_TEXTURE0 + unit);
  glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &texture);
  glActiveTexture(GL_TEXTURE0);
  return texture;
}

TEST(ShadowAtlasApi, EveryLampBindingMovesWithTheSettings) {
  test::context();
  GLint blocks = 0;
  glGetIntegerv(GL_MAX_SHADER_STORAGE_BUFFER_BINDINGS, &blocks);
  ASSERT_GE(blocks, 32) << "the test moves the blocks to 26..31";
  const test::View view = test::syntheticView();
  LampShadowSettings s;
  s.rule = LampShadowRule::FitAtlas;
  s.resolution = 1024;
  s.cache = false;
  GpuBindings& b = s.bindings;
  b.lampBlock = 26, b.lampSlotBlock = 27, b.lampFaceViewsBlock = 28, b.lampFaceBoundsBlock = 29;
  b.lampCountersBlock = 30, b.lampCoarseSlotBlock = 31;
  b.lampMapUnit = 26, b.lampDepthUnit = 27, b.lampCacheUnit = 28, b.inputUnit = 29;
  b.lampCasterSlotLocation = 40, b.lampCasterStaticLocation = 41;
  ShadowAtlas atlas(s);
  EXPECT_NE(atlas.glslDefines().find("#define SHADOWFIT_LAMP_BINDING 26\n"), std::string::npos);
  EXPECT_NE(atlas.glslDefines().find("#define SHADOWFIT_LAMP_CASTER_SLOT_LOCATION 40\n"), std::string::npos);
  Light lamp;
  lamp.type = LightType::Point;
  lamp.wsPosition = {0.0f, 2.0f, 0.0f};
  lamp.range = 30.0f;
  const LampId id = atlas.addLamp(lamp);

  // Sentinels where the defaults are: an engine's buffers and texture there stay.
  GLuint sentinel = 0, texture = 0;
  glCreateBuffers(1, &sentinel);
  glNamedBufferStorage(sentinel, 64, nullptr, 0);
  for (unsigned d = SHADOWFIT_DEFAULT_LAMP_BINDING; d <= SHADOWFIT_DEFAULT_LAMP_COARSE_SLOT_BINDING; ++d)
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, d, sentinel);
  glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &texture);
  glTextureStorage3D(texture, 1, GL_RGBA8, 4, 4, 1);
  for (unsigned u : {SHADOWFIT_DEFAULT_LAMP_MAP_UNIT, SHADOWFIT_DEFAULT_LAMP_DEPTH_UNIT}) glBindTextureUnit(u, texture);

  const GLuint depth = test::depthTexture(view);
  atlas.beginFrame({view.clipFromWorld, glm::vec3(0.0f, 4.0f, 12.0f), view.bounds});  // the synthetic camera's eye
  atlas.fit(depth, test::kWidth, test::kHeight);
  int passes = 0;
  atlas.drawCasters(CasterStage::Shadow, [&](const LampCasterPass& pass) {
    EXPECT_EQ(pass.slotLocation, 40u);
    EXPECT_EQ(pass.staticLocation, 41u);
    ++passes;
  });
  atlas.bindLookup();
  EXPECT_GT(passes, 0);
  EXPECT_FALSE(probe::readLampSlots(atlas).empty()) << "the reduction and the allocation ran at the moved bindings";
  EXPECT_EQ(atlas.shaderIndex(id), 0);
  for (unsigned moved = 26; moved <= 27; ++moved) EXPECT_NE(storageAt(moved), 0) << "block " << moved;
  EXPECT_EQ(arrayTextureOn(26), static_cast<GLint>(atlas.shadowMap()));
  EXPECT_EQ(arrayTextureOn(27), static_cast<GLint>(atlas.shadowMap()));
  for (unsigned d = SHADOWFIT_DEFAULT_LAMP_BINDING; d <= SHADOWFIT_DEFAULT_LAMP_COARSE_SLOT_BINDING; ++d)
    EXPECT_EQ(storageAt(d), static_cast<GLint>(sentinel)) << "default block " << d;
  for (unsigned u : {SHADOWFIT_DEFAULT_LAMP_MAP_UNIT, SHADOWFIT_DEFAULT_LAMP_DEPTH_UNIT})
    EXPECT_EQ(arrayTextureOn(u), static_cast<GLint>(texture)) << "default unit " << u;

  LampShadowSettings shared = s;
  shared.bindings.lampSlotBlock = shared.bindings.lampBlock;
  EXPECT_THROW(ShadowAtlas{shared}, std::invalid_argument);
  LampShadowSettings beyond = s;
  beyond.bindings.lampBlock = static_cast<unsigned>(blocks);
  try {
    ShadowAtlas refused(beyond);
    ADD_FAILURE() << "a binding past the context's limit";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("LampShadowSettings::bindings: storage block bindings must be below"), std::string::npos)
        << e.what();
  }
  glDeleteTextures(1, &texture);
  glDeleteBuffers(1, &sentinel);
  GLuint d = depth;
  glDeleteTextures(1, &d);
}

}  // namespace
}  // namespace shadowfit
