// The engine API as a new user meets it (include/shadowfit/light_fitter.hpp): the frame loop's
// four calls drawing a real shadow set, shaders through preprocess(), the footprint that never
// reads past a layer's edge, the clip convention refused by name, and validate()'s messages.
#include "core_support.hpp"

#include <shadowfit/light_fitter.hpp>
#include <shadowfit/light_fitter_probe.hpp>

#include <glm/gtc/type_ptr.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadowfit {
namespace {

using test::kHeight;
using test::kWidth;

// The engine's caster: the ground plane y = 0 over [-150, 150]^2 as one quad (its only caster, so
// every ground pixel is lit), drawn through the library's crop.
GLuint casterProgram(const LightFitter& fitter) {
  return test::casterProgram(fitter, "vec3(corner.x * 150.0, 0.0, corner.y * 150.0)");
}

// The engine's shading, as a compute pass over the camera depth: each ground pixel's visibility
// (-1 for sky) and whether its layer holds it within the filter's footprint of an edge.
GLuint lookupProgram(const LightFitter& fitter) {
  const std::string source = fitter.preprocess(R"(#version 450 core
#include "shadowfit/lookup.glsl"
layout(local_size_x = 8, local_size_y = 8) in;
layout(binding = 7) uniform sampler2D cameraDepth;
layout(r32f, binding = 1) uniform writeonly image2D visibilityOut;
layout(r32f, binding = 2) uniform writeonly image2D edgeOut;
layout(location = 0) uniform mat4 worldFromClip;
layout(location = 1) uniform vec3 wsToLight;
void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  ivec2 size = textureSize(cameraDepth, 0);
  if (any(greaterThanEqual(p, size))) return;
  float d = texelFetch(cameraDepth, p, 0).r;
  float visibility = -1.0, edge = 0.0;
  if (d < 1.0) {
    vec2 ndc = (vec2(p) + 0.5) / vec2(size) * 2.0 - 1.0;
    vec3 ws = shadowfitWorldFromCameraClip(vec4(ndc, d, 1.0), worldFromClip);
    vec3 n = vec3(0.0, 1.0, 0.0);
    int layer;
    visibility = shadowfitVisibility(ws, n, wsToLight, dot(n, wsToLight), layer);
    if (layer >= 0) {
      vec3 f = shadowfitFittedCoords(shadowfitBaseLight(ws).coords, layer);
      float inner = 1.0 - 2.0 * kShadowfitFootprintTexels / shadowfitLight.layerResolution;
      edge = max(abs(f.x), abs(f.y)) > inner ? 1.0 : 0.0;
    }
  }
  imageStore(visibilityOut, p, vec4(visibility));
  imageStore(edgeOut, p, vec4(edge));
}
)");
  return test::linkProgram({{GL_COMPUTE_SHADER, source}});
}

GLuint floatImage() {
  GLuint t = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &t);
  glTextureStorage2D(t, 1, GL_R32F, kWidth, kHeight);
  return t;
}

std::vector<float> readFloats(GLuint texture) {
  std::vector<float> out(static_cast<std::size_t>(kWidth * kHeight));
  glGetTextureImage(texture, 0, GL_RED, GL_FLOAT, static_cast<GLsizei>(out.size() * sizeof(float)), out.data());
  return out;
}

// Lit ground must read exactly 1 everywhere, the pixels next to the layer's edges included, under
// every filter. The layer is fitted (probe::fitBounds) to the middle of the view's box, so that
// all four of its edges cross visible ground: pixels within a footprint of an edge are served by
// the layer with a footprint that reaches past it (those past it count as lit, unread).
TEST(EngineApi, LitGroundIsExactlyLitAlongEveryLayerEdgeUnderEveryFilter) {
  test::context();
  const test::View v = test::syntheticView();
  const GLuint depth = test::depthTexture(v);
  glTextureParameteri(depth, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  const GLuint visibility = floatImage(), edge = floatImage();
  for (const char* filter : {"point", "bilinear", "pcf3", "pcf5", "pcf9", "gauss5", "castano5", "castano7"}) {
    LightFitSettings settings;
    settings.technique = FitTechnique::VisiblePixels;
    settings.shadowResolution = 32;  // texels wider than pixels: a footprint spans several pixels
    settings.filter = *ShadowFilter::parse(filter);
    LightFitter fitter(settings);
    const GLuint caster = casterProgram(fitter), lookup = lookupProgram(fitter);
    GLuint vao = 0;
    glCreateVertexArrays(1, &vao);
    glBindVertexArray(vao);

    // The frame loop: four fitter calls.
    fitter.beginFrame(fitToSceneBounds(v.sun, v.bounds, settings.shadowResolution), v.clipFromWorld);
    fitter.fit(depth, kWidth, kHeight);
    LightBounds middle = probe::readBounds(fitter);
    const glm::vec3 centre = 0.5f * (middle.min + middle.max), half = 0.25f * (middle.max - middle.min);
    middle.min = glm::vec3(glm::vec2(centre - half), middle.min.z);
    middle.max = glm::vec3(glm::vec2(centre + half), middle.max.z);
    probe::fitBounds(fitter, middle);
    glUseProgram(caster);
    for (const CasterPass& pass : fitter.casterPasses(CasterStage::Shadow)) {
      pass.bind();
      glProgramUniform1i(caster, 0, pass.layer);
      glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    fitter.bindLookup();

    glBindTextureUnit(7, depth);
    glBindImageTexture(1, visibility, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glBindImageTexture(2, edge, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_R32F);
    glProgramUniformMatrix4fv(lookup, 0, 1, GL_FALSE, glm::value_ptr(glm::inverse(v.clipFromWorld)));
    glProgramUniform3fv(lookup, 1, 1, glm::value_ptr(-v.sun.wsDirection));
    glUseProgram(lookup);
    glDispatchCompute((kWidth + 7) / 8, (kHeight + 7) / 8, 1);
    glMemoryBarrier(GL_TEXTURE_UPDATE_BARRIER_BIT);
    const std::vector<float> lit = readFloats(visibility), nearEdge = readFloats(edge);
    int ground = 0, edgePixels = 0, shadowed = 0;
    float least = 1.0f;
    for (std::size_t i = 0; i < lit.size(); ++i) {
      if (lit[i] < 0.0f) continue;
      ++ground;
      edgePixels += nearEdge[i] > 0.5f;
      if (lit[i] != 1.0f) ++shadowed, least = std::min(least, lit[i]);
    }
    EXPECT_GT(ground, kWidth * kHeight / 2) << filter;
    EXPECT_GE(edgePixels, 10) << filter << ": too few pixels next to a layer's edge to test";
    EXPECT_EQ(shadowed, 0) << filter << ": lit ground down to " << least;
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << filter;
    glUseProgram(0);
    glDeleteVertexArrays(1, &vao);
    glDeleteProgram(caster);
    glDeleteProgram(lookup);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteTextures(1, &depth);
  glDeleteTextures(1, &visibility);
  glDeleteTextures(1, &edge);
}

TEST(EngineApi, TheClipConventionIsRefusedByName) {
  test::context();
  const test::View v = test::syntheticView();
  LightFitSettings settings;
  settings.technique = FitTechnique::VisiblePixels;
  LightFitter fitter(settings);
  glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);  // GL's default: the mistake a new user makes
  try {
    fitter.beginFrame(v.sceneFit, v.clipFromWorld);
    ADD_FAILURE() << "beginFrame accepted GL's default clip space";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE)"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fitter.casterPasses(CasterStage::Shadow), std::logic_error);
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  EXPECT_NO_THROW(fitter.beginFrame(v.sceneFit, v.clipFromWorld));
}

TEST(EngineApi, PreprocessResolvesTheLibrarysFilesAndRefusesOthers) {
  test::context();
  LightFitSettings settings;
  settings.filter = *ShadowFilter::parse("pcf5");
  const LightFitter fitter(settings);
  const std::string text = fitter.preprocess("#version 450 core\n#include \"shadowfit/lookup.glsl\"\nvoid main() {}\n");
  EXPECT_EQ(text.rfind("#version 450 core\n", 0), 0u);
  EXPECT_NE(text.find("#define SHADOWFIT_FILTER_SIZE 5"), std::string::npos);
  EXPECT_NE(text.find("float shadowfitVisibility("), std::string::npos);
  EXPECT_FALSE(std::regex_search(text, std::regex(R"(^\s*#\s*include)", std::regex::multiline)));
  EXPECT_THROW(fitter.preprocess("#version 450 core\n#include \"shadowfit/nope.glsl\"\n"), std::invalid_argument);
  EXPECT_THROW(fitter.preprocess("void main() {}\n"), std::invalid_argument);

  // The engine's own includes: left as written for its include handling, or resolved by its
  // resolver (whose text may include the library's files and its own); shadowfit/ names stay the
  // library's whatever the resolver says.
  const std::string engine = "#version 450 core\n#include \"engine/material.glsl\"\nvoid main() {}\n";
  EXPECT_NE(fitter.preprocess(engine).find("#include \"engine/material.glsl\"\n"), std::string::npos);
  int asked = 0;
  const std::string resolved = fitter.preprocess(engine, [&asked](std::string_view name) -> std::optional<std::string> {
    ++asked;
    if (name == "engine/material.glsl") return "#include \"shadowfit/alpha_cutout.glsl\"\n#include \"engine/common.glsl\"\nfloat material;\n";
    if (name == "engine/common.glsl") return "float common_;\n";
    return std::nullopt;
  });
  EXPECT_EQ(asked, 2);
  EXPECT_NE(resolved.find("float material;"), std::string::npos);
  EXPECT_NE(resolved.find("float common_;"), std::string::npos);
  EXPECT_NE(resolved.find("bool shadowfitCutOut("), std::string::npos);
  EXPECT_FALSE(std::regex_search(resolved, std::regex(R"(^\s*#\s*include)", std::regex::multiline)));
  auto claimsEverything = [](std::string_view) -> std::optional<std::string> { return "float x;\n"; };
  EXPECT_THROW(fitter.preprocess("#version 450 core\n#include \"shadowfit/nope.glsl\"\n", claimsEverything), std::invalid_argument);
}

std::string problemWith(const LightFitSettings& s) {
  try {
    validate(s);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

TEST(EngineApi, ValidateNamesTheFieldAndThePointLightsSixFacesAreDerived) {
  LightFitSettings s;
  EXPECT_EQ(problemWith(s), "");
  s.partitions = 9;
  EXPECT_EQ(problemWith(s).rfind("LightFitSettings::partitions: must be 1..8", 0), 0u) << problemWith(s);
  s.partitions = 4;
  EXPECT_NE(problemWith(s).find("basic (the scene fit) has one layer"), std::string::npos);
  s.technique = FitTechnique::CountedPixels;
  s.research.source = ControlSource::ControlTexture;
  EXPECT_EQ(problemWith(s).rfind("LightFitSettings::research.source:", 0), 0u) << problemWith(s);
  s.research.source = ControlSource::CameraDepth;
  s.research.reduction = Reduction::Cpu;
  EXPECT_EQ(problemWith(s).rfind("LightFitSettings::partitions: the CPU reduction serves one layer", 0), 0u) << problemWith(s);
  s = LightFitSettings{};
  s.light = LightType::Point;
  s.technique = FitTechnique::Cascades;
  EXPECT_EQ(problemWith(s).rfind("LightFitSettings::light: a point light serves basic, fit-visible and fit-shadowed", 0), 0u);
  s.technique = FitTechnique::ShadowedPixels;
  s.partitions = 5;  // a point light's are per cube face
  EXPECT_EQ(problemWith(s).rfind("LightFitSettings::partitions: a point light takes 1..4 partitions per cube face, got 5", 0), 0u)
      << problemWith(s);
  s.partitions = 4;
  EXPECT_EQ(problemWith(s), "");
  EXPECT_EQ(s.layerCount(), 24);
  s.technique = FitTechnique::SceneBounds;
  EXPECT_NE(problemWith(s).find("basic (the scene fit) has one layer per cube face"), std::string::npos) << problemWith(s);
  s.technique = FitTechnique::ShadowedPixels;
  s.partitions = 1;  // the light's type gives the six faces
  EXPECT_EQ(problemWith(s), "");
  EXPECT_EQ(s.layerCount(), 6);
  s.layerBlend = 2.0f;
  EXPECT_EQ(problemWith(s).rfind("LightFitSettings::layerBlend:", 0), 0u);

  // The fitter serves the six faces it derived: six shadow passes, S' as a 3 x 2 atlas.
  test::context();
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  s.layerBlend = 0.0f;
  s.shadowResolution = 256;
  LightFitter fitter(s);
  EXPECT_EQ(fitter.layerCount(), 6);
  const std::span<const CasterPass> shadow = fitter.casterPasses(CasterStage::Shadow);
  ASSERT_EQ(shadow.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(shadow[static_cast<std::size_t>(k)].layer, k);
  const std::span<const CasterPass> coarse = fitter.casterPasses(CasterStage::Coarse);
  ASSERT_EQ(coarse.size(), 6u);
  const int side = probe::coarseResolution(s);
  EXPECT_EQ(coarse[4].viewport, glm::ivec4(side, side, side, side));
  // Two layers a face: twelve shadow passes (face k's layers 2k, 2k + 1), S' still six tiles, each
  // sqrt(2) times wider (the same share of the set's texels).
  s.partitions = 2;
  LightFitter paired(s);
  ASSERT_EQ(paired.casterPasses(CasterStage::Shadow).size(), 12u);
  ASSERT_EQ(paired.casterPasses(CasterStage::Coarse).size(), 6u);
  EXPECT_EQ(probe::coarseResolution(s), static_cast<int>(std::lround(256 * std::sqrt(2.0) / s.research.coarseDivisor)));
  LightFitSettings basic;
  EXPECT_TRUE(LightFitter(basic).casterPasses(CasterStage::Coarse).empty());
}

}  // namespace
}  // namespace shadowfit
