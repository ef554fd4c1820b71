// shadowfit::core on its own, as an engine sees it: only the public headers, a GL context and
// textures made here (no testbed scene or renderer). The fit of a synthetic camera depth against a
// CPU reduction, the GL state fit() promises to restore, overridden bindings, and the lookup GLSL
// compiled through an engine's own #include handling.
#include "core_support.hpp"

#include <shadowfit/light_fitter.hpp>
#include <shadowfit/light_fitter_probe.hpp>
#include <shadowfit/names.hpp>

#include <epoxy/gl.h>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadowfit {
namespace {

using test::context;
using test::depthTexture;
using test::kHeight;
using test::kWidth;
using test::syntheticView;
using test::View;

// The CPU's box of the scene-fit light coordinates of every non-sky pixel the light reaches, as
// the reduction reconstructs them.
LightBounds cpuBounds(const View& v) {
  const glm::dmat4 worldFromClip = glm::inverse(glm::dmat4(v.clipFromWorld));
  const glm::dmat4 lightClip = glm::dmat4(v.sceneFit.clipFromLight) * glm::dmat4(v.sceneFit.lightFromWorld);
  LightBounds b;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const float depth = v.depth[static_cast<std::size_t>(y * kWidth + x)];
      if (depth >= 1.0f) continue;
      const glm::dvec2 ndc = (glm::dvec2(x, y) + 0.5) / glm::dvec2(kWidth, kHeight) * 2.0 - 1.0;
      const glm::dvec4 world = worldFromClip * glm::dvec4(ndc, depth, 1.0);
      const glm::dvec4 light = lightClip * (world / world.w);
      const glm::vec3 c = glm::vec3(glm::dvec3(light) / light.w);
      if (std::abs(c.x) > 1.0f || std::abs(c.y) > 1.0f) continue;
      if (b.count++ == 0) b.min = b.max = c;
      b.min = glm::min(b.min, c);
      b.max = glm::max(b.max, c);
    }
  return b;
}

LightFitSettings visibleSettings() {
  LightFitSettings s;
  s.technique = FitTechnique::VisiblePixels;
  s.shadowResolution = 1024;
  return s;
}

TEST(Core, FitsASyntheticCameraDepthAsTheCpuReducesIt) {
  context();
  const View v = syntheticView();
  const GLuint depth = depthTexture(v);
  LightFitter fitter(visibleSettings());
  fitter.beginFrame(v.sceneFit, v.clipFromWorld);
  fitter.fit(depth, kWidth, kHeight);
  const LightBounds gpu = probe::readBounds(fitter);
  const LightBounds cpu = cpuBounds(v);
  ASSERT_GT(cpu.count, static_cast<std::uint32_t>(kWidth * kHeight / 2));
  EXPECT_EQ(gpu.count, cpu.count);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(gpu.min[k], cpu.min[k], 1e-4f) << k;
    EXPECT_NEAR(gpu.max[k], cpu.max[k], 1e-4f) << k;
  }
  // The crop maps the box onto the map with the padding: tighter than the scene fit.
  const LightCrop crop = probe::readCrop(fitter);
  EXPECT_TRUE(crop.fitted);
  EXPECT_GT(crop.scale.x, 1.0f);
  EXPECT_GT(crop.scale.y, 1.0f);
  glDeleteTextures(1, &depth);
}

// Everything fit() may bind, set to sentinels first, must read back the same afterwards.
struct BindingSnapshot {
  GLint program, activeTexture, genericUniform, genericStorage;
  GLint uniformAtLight, storageAtLight, storageAtBounds, storageAtBoundsStart, storageAtBoundsSize;
  GLint textureAtInput, samplerAtInput, textureAtCoarse, arrayAtInput;
  GLint image;

  static BindingSnapshot take(const GpuBindings& b) {
    BindingSnapshot s{};
    glGetIntegerv(GL_CURRENT_PROGRAM, &s.program);
    glGetIntegerv(GL_ACTIVE_TEXTURE, &s.activeTexture);
    glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &s.genericUniform);
    glGetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &s.genericStorage);
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, b.lightBlock, &s.uniformAtLight);
    glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, b.lightBlock, &s.storageAtLight);
    glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, b.boundsBlock, &s.storageAtBounds);
    glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_START, b.boundsBlock, &s.storageAtBoundsStart);
    glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_SIZE, b.boundsBlock, &s.storageAtBoundsSize);
    GLint active = 0;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
    glActiveTexture(GL_TEXTURE0 + b.inputUnit);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &s.textureAtInput);
    glGetIntegerv(GL_TEXTURE_BINDING_2D_ARRAY, &s.arrayAtInput);
    glGetIntegerv(GL_SAMPLER_BINDING, &s.samplerAtInput);
    glActiveTexture(GL_TEXTURE0 + b.coarseDepthUnit);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &s.textureAtCoarse);
    glActiveTexture(static_cast<GLenum>(active));
    glGetIntegeri_v(GL_IMAGE_BINDING_NAME, b.controlImageUnit, &s.image);
    return s;
  }
  bool operator==(const BindingSnapshot&) const = default;
};

TEST(Core, FitLeavesTheBindingsItTouchesAsItFoundThem) {
  context();
  const View v = syntheticView();
  const GLuint depth = depthTexture(v);
  for (FitTechnique technique : {FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels}) {
    LightFitSettings settings = visibleSettings();
    settings.technique = technique;
    LightFitter fitter(settings);
    probe::setKeepReconstructedControl(fitter, true);  // the image unit too
    const GpuBindings& b = fitter.settings().bindings;
    // Sentinels: a program, buffers (one bound as a range), 2D and array textures, a sampler, an image.
    GLuint buffers[3], textures[3], sampler = 0;
    glCreateBuffers(3, buffers);
    for (GLuint buffer : buffers) glNamedBufferStorage(buffer, 1024, nullptr, 0);
    glCreateTextures(GL_TEXTURE_2D, 2, textures);
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &textures[2]);
    glTextureStorage2D(textures[0], 1, GL_RGBA8, 4, 4);
    glTextureStorage2D(textures[1], 1, GL_RGBA32F, 4, 4);
    glTextureStorage3D(textures[2], 1, GL_RGBA8, 4, 4, 2);
    glCreateSamplers(1, &sampler);
    const GLuint program = glCreateProgram();
    const char* source = "#version 450 core\nlayout(local_size_x = 1) in;\nvoid main() {}\n";
    const GLuint shader = glCreateShader(GL_COMPUTE_SHADER);
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    glAttachShader(program, shader);
    glLinkProgram(program);
    glUseProgram(program);
    glBindBufferBase(GL_UNIFORM_BUFFER, b.lightBlock, buffers[0]);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, b.lightBlock, buffers[1]);
    glBindBufferRange(GL_SHADER_STORAGE_BUFFER, b.boundsBlock, buffers[2], 256, 512);
    glBindBuffer(GL_UNIFORM_BUFFER, buffers[1]);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buffers[0]);
    glBindTextureUnit(b.inputUnit, textures[0]);
    glBindTextureUnit(b.inputUnit, textures[2]);  // another target on the same unit must survive
    glBindSampler(b.inputUnit, sampler);
    glBindTextureUnit(b.coarseDepthUnit, textures[0]);
    glBindImageTexture(b.controlImageUnit, textures[1], 0, GL_FALSE, 0, GL_READ_WRITE, GL_RGBA32F);
    glActiveTexture(GL_TEXTURE7);
    const BindingSnapshot before = BindingSnapshot::take(b);

    fitter.beginFrame(v.sceneFit, v.clipFromWorld);
    fitter.fit(depth, kWidth, kHeight);
    EXPECT_TRUE(BindingSnapshot::take(b) == before) << toString(technique) << ": fit() changed a binding";
    probe::fitBounds(fitter, probe::readBounds(fitter));
    EXPECT_TRUE(BindingSnapshot::take(b) == before) << toString(technique) << ": fitBounds() changed a binding";
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

    glUseProgram(0);
    glDeleteProgram(program);
    glDeleteShader(shader);
    glDeleteBuffers(3, buffers);
    glDeleteTextures(3, textures);
    glDeleteSamplers(1, &sampler);
  }
  glDeleteTextures(1, &depth);
}

TEST(Core, OverriddenBindingsGiveTheSameFit) {
  context();
  const View v = syntheticView();
  const GLuint depth = depthTexture(v);
  auto fitWith = [&](const GpuBindings& bindings) {
    LightFitSettings settings = visibleSettings();
    settings.partitions = 3;
    settings.bindings = bindings;
    LightFitter fitter(settings);
    fitter.beginFrame(v.sceneFit, v.clipFromWorld);
    fitter.fit(depth, kWidth, kHeight);
    return probe::readLayers(fitter);
  };
  GpuBindings moved;
  moved.lightBlock = 9;
  moved.boundsBlock = 11;
  moved.inputUnit = 12;
  moved.coarseDepthUnit = 13;
  moved.controlImageUnit = 3;
  const std::vector<LightLayer> a = fitWith(GpuBindings{}), b = fitWith(moved);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].used, b[k].used) << k;
    EXPECT_EQ(a[k].crop.scale, b[k].crop.scale) << k;
    EXPECT_EQ(a[k].crop.bias, b[k].crop.bias) << k;
  }
  EXPECT_TRUE(a[0].used);

  GpuBindings clash;
  clash.boundsBlock = clash.lightBlock;
  LightFitSettings settings = visibleSettings();
  settings.bindings = clash;
  EXPECT_THROW(LightFitter{settings}, std::invalid_argument);
  settings.bindings = GpuBindings{};
  settings.bindings.shadowMapUnit = 100000;
  EXPECT_THROW(LightFitter{settings}, std::invalid_argument);
  glDeleteTextures(1, &depth);
}

TEST(Core, LookupCompilesInAnEngineShaderWithTheBindingsItWasGiven) {
  context();
  const std::vector<std::string> files = glslFiles();
  for (const char* name : {"shadowfit/lookup.glsl", "shadowfit/light_space.glsl", "shadowfit/caster_depth.glsl",
                           "shadowfit/gpu_contract.h"})
    EXPECT_NE(std::find(files.begin(), files.end(), name), files.end()) << name;
  EXPECT_THROW(glslSource("shadowfit/nope.glsl"), std::invalid_argument);

  for (const char* filter : {"point", "pcf5", "gauss3", "castano5", "bilinear"}) {
    LightFitSettings settings = visibleSettings();
    settings.filter = *ShadowFilter::parse(filter);
    settings.bindings.lightBlock = 6;
    settings.bindings.shadowMapUnit = 8;
    settings.bindings.shadowDepthUnit = 9;
    settings.bindings.shadowLinearUnit = 10;
    LightFitter fitter(settings);
    // The library's preprocessor: its defines after #version, its includes from the embedded text.
    const std::string text = fitter.preprocess("#version 450 core\n#include \"shadowfit/lookup.glsl\"\n"
                                               "in vec3 wsPosition;\nin vec3 wsNormal;\nout vec4 color;\n"
                                               "void main() {\n  int layer;\n"
                                               "  color = vec4(shadowfitVisibility(wsPosition, normalize(wsNormal), "
                                               "vec3(0.0, 1.0, 0.0), 0.7, layer));\n}\n");
    EXPECT_FALSE(std::regex_search(text, std::regex(R"(^\s*#\s*include)", std::regex::multiline))) << filter;
    std::string log;
    const GLuint shader = test::compileShader(GL_FRAGMENT_SHADER, text, log);
    ASSERT_NE(shader, 0u) << filter << ": " << log;
    const GLuint program = glCreateProgram();
    glAttachShader(program, shader);
    glLinkProgram(program);
    GLint linked = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    ASSERT_TRUE(linked) << filter;
    // The samplers this filter uses sit on the units given; the light block on its binding.
    int samplers = 0;
    for (auto [name, expected] : {std::pair{"shadowfitShadowMap", 8}, {"shadowfitShadowMapDepth", 9}, {"shadowfitShadowMapLinear", 10}}) {
      const GLint location = glGetUniformLocation(program, name);
      if (location < 0) continue;  // not used by this filter
      GLint unit = -1;
      glGetUniformiv(program, location, &unit);
      EXPECT_EQ(unit, expected) << filter << " " << name;
      ++samplers;
    }
    EXPECT_GE(samplers, 1) << filter;
    GLint block = -1;
    glGetActiveUniformBlockiv(program, glGetUniformBlockIndex(program, "ShadowfitLight"), GL_UNIFORM_BLOCK_BINDING, &block);
    EXPECT_EQ(block, 6) << filter;
    glDeleteProgram(program);
    glDeleteShader(shader);
  }
}

template <typename Enum>
void expectNamesRoundTrip(std::size_t count) {
  const std::vector<std::string> names = namesOf<Enum>();
  EXPECT_EQ(names.size(), count);
  for (const std::string& name : names) {
    const std::optional<Enum> value = fromString<Enum>(name);
    ASSERT_TRUE(value.has_value()) << name;
    EXPECT_EQ(toString(*value), name);
  }
  EXPECT_FALSE(fromString<Enum>("nope").has_value());
  EXPECT_FALSE(fromString<Enum>("").has_value());
}

TEST(Core, EveryValueHasOneNameThatParsesBack) {
  expectNamesRoundTrip<FitTechnique>(6);
  expectNamesRoundTrip<ControlSource>(2);
  expectNamesRoundTrip<Reduction>(3);
  expectNamesRoundTrip<DepthRange>(2);
  expectNamesRoundTrip<LightDepth>(2);
  expectNamesRoundTrip<OutsideFit>(2);
  expectNamesRoundTrip<PartitionLayout>(4);
  expectNamesRoundTrip<KeepTest>(2);
  expectNamesRoundTrip<KeepPlane>(2);
  EXPECT_EQ(*fromString<Reduction>("gpu-single-group"), Reduction::GpuSingleGroup);
  EXPECT_STREQ(toString(FitTechnique::ShadowedPixels), "fit-shadowed");
  EXPECT_STREQ(toString(FitTechnique::Lispsm), "lispsm");
  EXPECT_STREQ(toString(KeepPlane::Receiver), "receiver");
}

}  // namespace
}  // namespace shadowfit
