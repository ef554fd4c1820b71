// The library's passes do not depend on the GL state an engine leaves behind: every state a depth
// pass or its clear obeys is driven to a wrong value before each library call, and the maps drawn
// must be those of a clean context, over two frames with the light moved between them (a clear
// that did not happen would leave last frame's depths under this frame's).
#include "core_support.hpp"

#include <shadowfit/light_fitter.hpp>
#include <shadowfit/light_fitter_probe.hpp>

#include <gtest/gtest.h>

#include <span>
#include <string>
#include <vector>

namespace shadowfit {
namespace {

// The engine's casters: the ground plane y = 0 over [-150, 150]^2 and a 4 m square roof 1.5 m
// above it (instance 1), which shadows the ground, drawn through the library's crop.
GLuint casterProgram(const LightFitter& fitter) {
  return test::casterProgram(fitter, "gl_InstanceID == 0 ? vec3(corner.x * 150.0, 0.0, corner.y * 150.0) : "
                                     "vec3(corner.x * 2.0, 1.5, corner.y * 2.0)");
}

// What an engine may have left on from its own passes, each wrong for a depth pass.
void leaveEngineState(GLuint engineFramebuffer) {
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, engineFramebuffer);
  glDepthMask(GL_FALSE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, 0, 3, 3);
  glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_FRONT_AND_BACK);
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(4.0f, 4096.0f);
  glDepthRangef(0.25f, 0.5f);
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
}

void resetState() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDepthMask(GL_TRUE);
  glDisable(GL_SCISSOR_TEST);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDisable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glDisable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(0.0f, 0.0f);
  glDepthRangef(0.0f, 1.0f);
  glDepthFunc(GL_LESS);
}

std::vector<float> readDepth(GLuint texture, GLenum target) {
  GLint w = 0, h = 0, d = 1;
  glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_WIDTH, &w);
  glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_HEIGHT, &h);
  if (target == GL_TEXTURE_2D_ARRAY) glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_DEPTH, &d);
  std::vector<float> out(static_cast<std::size_t>(w) * h * d);
  glGetTextureImage(texture, 0, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(out.size() * sizeof(float)), out.data());
  return out;
}

struct Maps {
  std::vector<float> set, coarse;
};

// Two frames of the frame loop, the sun moved between them; `pollute`: the engine's state made
// wrong before each library call. Returns the second frame's layers and S'.
Maps drawTwoFrames(const LightFitSettings& settings, bool pollute, GLuint engineFramebuffer) {
  const test::View v = test::syntheticView();
  const GLuint depth = test::depthTexture(v);
  LightFitter fitter(settings);
  const GLuint caster = casterProgram(fitter);
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  auto engine = [&] {
    if (pollute) leaveEngineState(engineFramebuffer);
  };
  auto draw = [&](CasterStage stage) {
    engine();
    const std::span<const CasterPass> passes = fitter.casterPasses(stage);
    if (pollute) {  // the clears put back what they changed
      GLboolean depthMask = GL_TRUE;
      glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask);
      EXPECT_EQ(depthMask, GL_FALSE);
      EXPECT_TRUE(glIsEnabled(GL_SCISSOR_TEST));
    }
    for (const CasterPass& pass : passes) {
      engine();
      pass.bind();
      glUseProgram(caster);
      glBindVertexArray(vao);
      glProgramUniform1i(caster, 0, pass.layer);
      glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, 2);
    }
  };
  for (const glm::vec3 toSun : {glm::vec3(0.4f, 1.0f, 0.3f), glm::vec3(-0.5f, 1.0f, -0.2f)}) {
    Light sun = v.sun;
    sun.wsDirection = -glm::normalize(toSun);
    engine();
    fitter.beginFrame(fitToSceneBounds(sun, v.bounds, settings.shadowResolution), v.clipFromWorld);
    draw(CasterStage::Coarse);
    engine();
    fitter.fit(depth, test::kWidth, test::kHeight);
    draw(CasterStage::Shadow);
    engine();
    fitter.bindLookup();
  }
  resetState();
  Maps maps{readDepth(fitter.shadowMap(), GL_TEXTURE_2D_ARRAY), {}};
  if (const GLuint coarse = probe::coarseMap(fitter)) maps.coarse = readDepth(coarse, GL_TEXTURE_2D);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  glDeleteVertexArrays(1, &vao);
  glDeleteProgram(caster);
  glDeleteTextures(1, &depth);
  return maps;
}

int countDifferent(const std::vector<float>& a, const std::vector<float>& b) {
  int n = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(EngineState, CasterPassesDrawTheSameMapsWhateverStateTheEngineLeft) {
  test::context();
  GLuint engineTarget = 0, engineFramebuffer = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &engineTarget);
  glTextureStorage2D(engineTarget, 1, GL_RGBA8, 16, 16);
  glCreateFramebuffers(1, &engineFramebuffer);
  glNamedFramebufferTexture(engineFramebuffer, GL_COLOR_ATTACHMENT0, engineTarget, 0);
  for (FitTechnique technique : {FitTechnique::SceneBounds, FitTechnique::ShadowedPixels}) {
    LightFitSettings settings;
    settings.technique = technique;
    settings.shadowResolution = 128;
    const Maps clean = drawTwoFrames(settings, false, engineFramebuffer);
    const Maps polluted = drawTwoFrames(settings, true, engineFramebuffer);
    const std::string name(toString(technique));
    ASSERT_EQ(clean.set.size(), polluted.set.size());
    ASSERT_EQ(clean.coarse.size(), polluted.coarse.size());
    EXPECT_EQ(technique == FitTechnique::ShadowedPixels, !clean.coarse.empty()) << name;
    int drawn = 0;  // the test sees casters, not only the clear
    for (float d : clean.set) drawn += d < 1.0f;
    EXPECT_GT(drawn, static_cast<int>(clean.set.size()) / 2) << name;
    EXPECT_EQ(countDifferent(clean.set, polluted.set), 0) << name << ": layers";
    EXPECT_EQ(countDifferent(clean.coarse, polluted.coarse), 0) << name << ": S'";
  }
  glDeleteFramebuffers(1, &engineFramebuffer);
  glDeleteTextures(1, &engineTarget);
}

// The library's default texture units keep off 0..15, where an engine binds its materials: a
// frame of every call, with every filter's and S''s lookups bound, leaves an engine's textures and
// samplers on those units as it bound them.
TEST(EngineState, TheFrameLoopLeavesTheEnginesTextureUnitsAlone) {
  test::context();
  constexpr GLuint kUnits = 16;
  std::vector<GLuint> textures(kUnits), samplers(kUnits);
  glCreateTextures(GL_TEXTURE_2D, kUnits, textures.data());
  glCreateSamplers(kUnits, samplers.data());
  for (GLuint u = 0; u < kUnits; ++u) {
    glTextureStorage2D(textures[u], 1, GL_RGBA8, 4, 4);
    glBindTextureUnit(u, textures[u]);
    glBindSampler(u, samplers[u]);
  }
  for (const char* filter : {"pcf5", "castano5", "evsm", "pcss"}) {
    LightFitSettings settings;
    settings.technique = FitTechnique::ShadowedPixels;
    settings.shadowResolution = 128;
    settings.filter = *ShadowFilter::parse(filter);
    settings.research.outside = OutsideFit::CoarseMap;
    const test::View v = test::syntheticView();
    const GLuint depth = test::depthTexture(v);
    LightFitter fitter(settings);
    fitter.beginFrame(v.sceneFit, v.clipFromWorld);
    fitter.casterPasses(CasterStage::Coarse);
    fitter.fit(depth, test::kWidth, test::kHeight);
    fitter.casterPasses(CasterStage::Shadow);
    fitter.bindLookup();
    for (GLuint u = 0; u < kUnits; ++u) {
      GLint texture = 0, sampler = 0;
      glGetIntegeri_v(GL_TEXTURE_BINDING_2D, u, &texture);
      glGetIntegeri_v(GL_SAMPLER_BINDING, u, &sampler);
      EXPECT_EQ(static_cast<GLuint>(texture), textures[u]) << filter << ": unit " << u;
      EXPECT_EQ(static_cast<GLuint>(sampler), samplers[u]) << filter << ": unit " << u;
    }
    glDeleteTextures(1, &depth);
  }
  glDeleteTextures(kUnits, textures.data());
  glDeleteSamplers(kUnits, samplers.data());
}

}  // namespace
}  // namespace shadowfit
