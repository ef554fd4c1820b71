// Post-filters (thesis §4.3) on synthetic shadow maps through a compute shader that includes the
// library's shaders/shadowfit/filters.glsl, and the bias on scenes built to provoke acne and
// peter-panning.
#include "gl/embedded_shaders.hpp"
#include "gl/shader_library.hpp"
#include "reference/ray_scene.hpp"
#include "reference/shadow_metrics.hpp"
#include "render/metrics_pass.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/shapes.hpp"
#include "test_support.hpp"

#include <shadowfit/shadow_filter.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <random>

namespace shadowfit {
namespace {

// Evaluates the gather filter and the texelFetch reference at given (u, v, reference) samples.
class FilterProbe {
 public:
  explicit FilterProbe(int mapSize) : size_(mapSize) {
    test::glContext();
    std::map<std::string, std::string, std::less<>> sources;
    for (const gl::EmbeddedShader& s : gl::coreShaders()) sources.emplace(s.path, s.source);
    sources["probe.comp"] = R"(#version 450 core
layout(local_size_x = 64) in;
#include "shadowfit/filters.glsl"
layout(binding = 1) uniform sampler2DArray rawMap;
layout(binding = 2) uniform sampler2DArrayShadow linearMap;
layout(std430, binding = 0) readonly buffer Samples { vec4 samples[]; };
layout(std430, binding = 1) writeonly buffer Results { vec2 results[]; };
layout(location = 0) uniform int n;
layout(location = 1) uniform int gaussian;
layout(location = 2) uniform int castano;
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(samples.length())) return;
  vec4 s = samples[i];
  vec2 gradient = vec2(s.w, -0.5 * s.w);
  vec3 uv = vec3(s.xy, 0.0);
  float filtered = castano != 0 ? shadowfitCastanoShadow(linearMap, uv, s.z, gradient, n)
                                 : shadowfitFilteredShadow(rawMap, uv, s.z, gradient, n, gaussian != 0);
  results[i] = vec2(filtered, shadowfitFilteredShadowByFetch(rawMap, uv, s.z, gradient, n, gaussian != 0));
}
)";
    program_ = gl::ShaderLibrary(sources).build({{GL_COMPUTE_SHADER, "probe.comp"}});
    map_ = gl::createTexture(GL_TEXTURE_2D_ARRAY);  // a set of one layer, as the renderer's
    glTextureStorage3D(map_.id(), 1, GL_DEPTH_COMPONENT32F, size_, size_, 1);
    linear_ = gl::createSampler();
    raw_ = gl::createSampler();
    for (GLuint s : {linear_.id(), raw_.id()}) {
      glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, s == linear_.id() ? GL_LINEAR : GL_NEAREST);
      glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, s == linear_.id() ? GL_LINEAR : GL_NEAREST);
      glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    }
    glSamplerParameteri(linear_.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glSamplerParameteri(linear_.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  }

  void setDepths(const std::vector<float>& depths) {
    glTextureSubImage3D(map_.id(), 0, 0, 0, 0, size_, size_, 1, GL_DEPTH_COMPONENT, GL_FLOAT, depths.data());
  }

  // Returns (gather, fetch) per sample (u, v, reference, receiver-plane slope g: the gradient is
  // (g, -g / 2) in depth per texel).
  std::vector<glm::vec2> run(const std::vector<glm::vec4>& samples, const ShadowFilter& filter) {
    gl::Buffer in = gl::createBuffer(), out = gl::createBuffer();
    glNamedBufferStorage(in.id(), static_cast<GLsizeiptr>(samples.size() * sizeof(glm::vec4)), samples.data(), 0);
    glNamedBufferStorage(out.id(), static_cast<GLsizeiptr>(samples.size() * sizeof(glm::vec2)), nullptr, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, in.id());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, out.id());
    glBindTextureUnit(1, map_.id());
    glBindSampler(1, raw_.id());
    glBindTextureUnit(2, map_.id());
    glBindSampler(2, linear_.id());
    glUseProgram(program_.id());
    const int n = filter.kind == ShadowFilter::Kind::Bilinear ? 1 : filter.size;
    glProgramUniform1i(program_.id(), 0, n);
    glProgramUniform1i(program_.id(), 1, filter.kind == ShadowFilter::Kind::Gaussian ? 1 : 0);
    glProgramUniform1i(program_.id(), 2, filter.kind == ShadowFilter::Kind::Castano ? 1 : 0);
    glDispatchCompute(static_cast<GLuint>((samples.size() + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::vec2> results(samples.size());
    glGetNamedBufferSubData(out.id(), 0, static_cast<GLsizeiptr>(results.size() * sizeof(glm::vec2)), results.data());
    return results;
  }

  int size() const { return size_; }

 private:
  int size_;
  gl::Program program_;
  gl::Texture map_;
  gl::Sampler linear_, raw_;
};

std::vector<ShadowFilter> filteredKinds() {
  std::vector<ShadowFilter> out;
  for (const std::string& name : ShadowFilter::names())
    if (name != "point" && name != "pcss" && name != "evsm") out.push_back(*ShadowFilter::parse(name));  // tests/soft_shadow_test.cpp
  return out;
}

TEST(Filters, WeightsOfEveryKernelSumToOne) {
  FilterProbe probe(64);
  probe.setDepths(std::vector<float>(64 * 64, 0.5f));
  std::mt19937 random(3);
  std::uniform_real_distribution<float> u(0.1f, 0.9f);
  std::vector<glm::vec4> lit, dark;
  for (int i = 0; i < 64; ++i) {
    const float x = u(random), y = u(random);
    lit.emplace_back(x, y, 0.25f, 0.0f);   // in front of every texel
    dark.emplace_back(x, y, 0.75f, 0.0f);  // behind every texel
  }
  for (const ShadowFilter& f : filteredKinds()) {
    for (const glm::vec2& r : probe.run(lit, f)) EXPECT_NEAR(r.x, 1.0f, 1e-5f) << f.name();
    for (const glm::vec2& r : probe.run(dark, f)) EXPECT_NEAR(r.x, 0.0f, 1e-5f) << f.name();
  }
}

TEST(Filters, StraightEdgeGivesAMonotonicRampThatWidensWithN) {
  // Occluder (depth 0.2) over the left half of a 64^2 map, open (1.0) on the right.
  FilterProbe probe(64);
  std::vector<float> depths(64 * 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) depths[static_cast<std::size_t>(y * 64 + x)] = x < 32 ? 0.2f : 1.0f;
  probe.setDepths(depths);
  std::vector<glm::vec4> sweep;
  for (int i = 0; i <= 400; ++i) sweep.emplace_back(0.25f + 0.5f * static_cast<float>(i) / 400.0f, 0.5f, 0.5f, 0.0f);
  auto rampWidth = [&](const ShadowFilter& f) {
    const std::vector<glm::vec2> r = probe.run(sweep, f);
    float first = -1.0f, last = -1.0f;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (i > 0) {
        EXPECT_GE(r[i].x, r[i - 1].x - 1e-6f) << f.name() << " not monotonic at " << i;
      }
      if (r[i].x > 0.02f && first < 0.0f) first = sweep[i].x;
      if (r[i].x < 0.98f) last = sweep[i].x;
    }
    EXPECT_NEAR(r.front().x, 0.0f, 1e-6f) << f.name();
    EXPECT_NEAR(r.back().x, 1.0f, 1e-6f) << f.name();
    return (last - first) * 64.0f;  // in texels
  };
  for (const char* kind : {"pcf", "gauss"}) {
    float previous = rampWidth(*ShadowFilter::parse("bilinear"));
    for (int n = 3; n <= 9; n += 2) {
      const float width = rampWidth(*ShadowFilter::parse(kind + std::to_string(n)));
      EXPECT_GT(width, previous) << kind << n;
      previous = width;
    }
  }
  const float castano5 = rampWidth(*ShadowFilter::parse("castano5"));
  EXPECT_GT(castano5, rampWidth(*ShadowFilter::parse("bilinear")));
  EXPECT_GT(rampWidth(*ShadowFilter::parse("castano7")), castano5);
}

TEST(Filters, GatherBuiltFilterEqualsExplicitTexelFetchComparisons) {
  FilterProbe probe(32);
  std::mt19937 random(11);
  std::uniform_real_distribution<float> depth(0.0f, 1.0f), uv(0.0f, 1.0f);
  std::vector<float> depths(32 * 32);
  for (float& d : depths) d = depth(random);
  probe.setDepths(depths);
  std::vector<glm::vec4> samples;
  std::uniform_real_distribution<float> slope(-0.02f, 0.02f);
  for (int i = 0; i < 500; ++i) samples.emplace_back(uv(random), uv(random), depth(random), i % 2 ? slope(random) : 0.0f);
  for (const ShadowFilter& f : filteredKinds()) {
    if (f.kind == ShadowFilter::Kind::Castano) continue;  // a different kernel, by hardware bilinear taps
    for (const glm::vec2& r : probe.run(samples, f)) ASSERT_NEAR(r.x, r.y, 1e-5f) << f.name();
  }
}

struct Census {
  ShadowMetrics metrics;
  PixelSamples samples;
  std::vector<Truth> truth;
  float texelSize = 0.0f;
};

Census renderCensus(const Scene& scene, FitTechnique technique, const ShadowFilter& filter, int size, int shadowRes) {
  RenderSettings settings;
  settings.width = size;
  settings.height = size;
  settings.fit.shadowResolution = shadowRes;
  settings.fit.filter = filter;
  settings.fit.technique = technique;
  test::TracedRenderer traced(scene, settings);
  test::TracedFrame f = traced.frame(0.0);
  Census c;
  c.metrics = measureShadows(f.samples, f.truth);
  c.samples = std::move(f.samples);
  c.truth = std::move(f.truth);
  const LightCrop crop = probe::readCrop(traced.renderer().fitter());
  c.texelSize = traced.renderer().lightTransform().texelSizeAt0 / std::min(crop.scale.x, crop.scale.y);
  return c;
}

TEST(Bias, GrazingSunOnAFlatPlaneHasNoAcneForAnyTechniqueOrFilter) {
  Scene scene = makeBoxOverPlaneScene();
  scene.staticMeshes.resize(1);  // the plane alone
  const float angle = glm::radians(80.0f);
  scene.sun.wsDirection = glm::normalize(glm::vec3(std::sin(angle), -std::cos(angle), 0.3f * std::sin(angle)));
  scene.finalize();
  for (FitTechnique technique : {FitTechnique::SceneBounds, FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels}) {
    for (const std::string& name : ShadowFilter::names()) {
      const Census c = renderCensus(scene, technique, *ShadowFilter::parse(name), 128, 1024);
      EXPECT_GT(c.metrics.receivers, 5000);
      EXPECT_LT(c.metrics.falseShadow, 0.001) << toString(technique) << "/" << name;
    }
  }
}

TEST(Bias, BoxStandingOnThePlaneKeepsItsShadowAtTheContactLine) {
  Scene scene = makeBoxOverPlaneScene();
  scene.staticMeshes[1].mesh = {};
  shapes::addBox(scene.staticMeshes[1].mesh, glm::translate(glm::mat4(1.0f), {0.0f, 0.5f, 0.0f}), glm::vec3(1.0f),
                 {0.8f, 0.3f, 0.2f});
  scene.sun.wsDirection = glm::normalize(glm::vec3(0.6f, -0.7f, 0.5f));
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{1.9f, 1.0f, 1.7f}, {0.6f, 0.0f, 0.55f}, glm::radians(50.0f)}}});
  scene.finalize();
  for (FitTechnique technique : {FitTechnique::SceneBounds, FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels})
    for (const char* name : {"point", "bilinear", "pcf5", "gauss5", "pcf9", "castano5", "castano7"}) {
      const Census c = renderCensus(scene, technique, *ShadowFilter::parse(name), 256, 512);
      // Truth-shadowed plane pixels within 2 texels of the cube's base on its shadow side (the +x
      // and +z faces), away from the corners, where the filter's footprint meets the shadow's
      // lateral edges and a partial factor is right.
      const ShadowFilter filter = *ShadowFilter::parse(name);
      const float corner = (filter.radiusTexels() + 1.0f) * c.texelSize;
      int near = 0, leaks = 0;
      for (std::size_t i = 0; i < c.truth.size(); ++i) {
        if (c.truth[i] != Truth::Shadowed) continue;
        const glm::vec3 p(c.samples.position[i]);
        if (std::abs(p.y) > 1e-3f) continue;
        auto nearFace = [&](float across, float along) {
          return across >= 0.5f && across <= 0.5f + 2.0f * c.texelSize && std::abs(along) <= 0.5f - corner;
        };
        if (!nearFace(p.x, p.z) && !nearFace(p.z, p.x)) continue;
        ++near;
        leaks += c.samples.shadow[i].x >= 0.5f ? 1 : 0;
      }
      EXPECT_GT(near, 20) << toString(technique) << "/" << name;
      EXPECT_LT(leaks, near / 100 + 1) << toString(technique) << "/" << name << ": " << leaks << " of " << near;
    }
}

}  // namespace
}  // namespace shadowfit
