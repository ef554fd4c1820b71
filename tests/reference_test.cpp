// Ground truth and metrics: Embree against geometry known by hand, the GPU's skinning against the
// CPU mirror the ray tracer uses, texels per pixel by hand, and the resolution property.
#include "gl/embedded_shaders.hpp"
#include "render/testbed_shaders.hpp"
#include "gl/shader_library.hpp"
#include "reference/ray_scene.hpp"
#include "reference/shadow_metrics.hpp"
#include "render/metrics_pass.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace shadowfit {
namespace {

struct FrameData {
  PixelSamples samples;
  std::vector<Truth> truth;
  glm::vec3 eye;
};

FrameData renderAndTrace(const Scene& scene, LightType light, int width, int height, int shadowRes, double t) {
  RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.fit.shadowResolution = shadowRes;
  settings.fit.light = light;
  test::TracedRenderer traced(scene, settings);
  test::TracedFrame f = traced.frame(t);
  return FrameData{std::move(f.samples), std::move(f.truth), traced.renderer().camera().wsEye};
}

TEST(GroundTruth, EmbreeMaskMatchesTheBoxShadowExactlyAwayFromSilhouettes) {
  const Scene scene = makeBoxOverPlaneScene();
  const int size = 256;
  const FrameData d = renderAndTrace(scene, LightType::Sun, size, size, 1024, 0.0);
  // Analytic class of a pixel from its read-back position: 0 sky, 1 plane lit, 2 plane in the
  // shadow square |x|, |z| < 0.5, 3 the cube's top face (lit), 4 the cube's sides (no N.L).
  auto analytic = [&](int x, int y) {
    const std::size_t i = d.samples.index(x, y);
    if (!d.samples.isGeometry(i)) return 0;
    const glm::vec3 p(d.samples.position[i]);
    if (std::abs(p.y) < 1e-3f) return (std::abs(p.x) < 0.5f && std::abs(p.z) < 0.5f) ? 2 : 1;
    return std::abs(p.y - 2.0f) < 1e-3f ? 3 : 4;
  };
  int checked = 0, shadowed = 0, wrong = 0;
  for (int y = 1; y < size - 1; ++y)
    for (int x = 1; x < size - 1; ++x) {
      const int c = analytic(x, y);
      bool band = false;  // one pixel around every silhouette and shadow outline
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) band = band || analytic(x + dx, y + dy) != c;
      if (band || c == 0) continue;
      const Truth truth = d.truth[d.samples.index(x, y)];
      const Truth expected = c == 4 ? Truth::NotReceiver : (c == 2 ? Truth::Shadowed : Truth::Lit);
      ++checked;
      shadowed += expected == Truth::Shadowed ? 1 : 0;
      wrong += truth != expected ? 1 : 0;
    }
  EXPECT_GT(checked, size * size / 2);
  EXPECT_GT(shadowed, 150);
  EXPECT_EQ(wrong, 0);
}

TEST(GroundTruth, RayTracedSurfaceIsTheRasterizedOneIncludingTheSkinnedWalker) {
  // Close-up of the walker: every geometry pixel's read-back position lies on the Embree surface
  // (the CPU-skinned walker included) within float precision.
  const Scene scene = makeDefaultScene();
  const FrameData d = renderAndTrace(scene, LightType::Sun, 240, 136, 512, 12.0);
  RayScene rays(scene);
  rays.update(scene.evaluate(12.0));
  int geometry = 0, agree = 0;
  for (std::size_t i = 0; i < d.samples.position.size(); ++i) {
    if (!d.samples.isGeometry(i)) continue;
    const glm::vec3 p(d.samples.position[i]);
    const float distance = glm::length(p - d.eye);
    const float hit = rays.firstHit(d.eye, (p - d.eye) / distance);
    ++geometry;
    agree += std::abs(hit - distance) < 1e-3f * distance ? 1 : 0;
  }
  EXPECT_GT(geometry, 240 * 136 / 2);
  // Pixels on silhouettes may see a neighbouring triangle; nearly all must agree.
  EXPECT_GT(agree, geometry * 99 / 100) << agree << " of " << geometry;
}

TEST(GroundTruth, GpuSkinningShaderMatchesTheCpuMirror) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  const Character& walker = scene.characters.front();
  const std::vector<glm::mat4> skin = walker.skinMatrices(3.7);
  std::map<std::string, std::string, std::less<>> sources;
  for (const gl::EmbeddedShader& s : gl::coreShaders()) sources.emplace(s.path, s.source);
  for (const gl::EmbeddedShader& s : gl::testbedShaders()) sources.emplace(s.path, s.source);
  sources["skin_test.comp"] = R"(#version 450 core
layout(local_size_x = 64) in;
#include "common/skinning.glsl"
struct SkinInput { vec4 position; uvec4 joints; vec4 weights; };
layout(std430, binding = 3) readonly buffer Inputs { SkinInput inputs[]; };
layout(std430, binding = 4) writeonly buffer Outputs { vec4 outputs[]; };
void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= uint(inputs.length())) return;
  outputs[i] = skinMatrix(inputs[i].joints, inputs[i].weights) * vec4(inputs[i].position.xyz, 1.0);
}
)";
  const gl::Program program = gl::ShaderLibrary(sources).build({{GL_COMPUTE_SHADER, "skin_test.comp"}});
  struct SkinInput {
    glm::vec4 position;
    glm::uvec4 joints;
    glm::vec4 weights;
  };
  std::vector<SkinInput> inputs;
  for (const SkinnedVertex& v : walker.mesh.vertices) inputs.push_back({glm::vec4(v.position, 1.0f), glm::uvec4(v.joints), v.weights});
  gl::Buffer matrices = gl::createBuffer(), in = gl::createBuffer(), out = gl::createBuffer();
  glNamedBufferStorage(matrices.id(), static_cast<GLsizeiptr>(skin.size() * sizeof(glm::mat4)), skin.data(), 0);
  glNamedBufferStorage(in.id(), static_cast<GLsizeiptr>(inputs.size() * sizeof(SkinInput)), inputs.data(), 0);
  glNamedBufferStorage(out.id(), static_cast<GLsizeiptr>(inputs.size() * sizeof(glm::vec4)), nullptr, 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, matrices.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, in.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, out.id());
  glUseProgram(program.id());
  glDispatchCompute(static_cast<GLuint>((inputs.size() + 63) / 64), 1, 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::vector<glm::vec4> gpu(inputs.size());
  glGetNamedBufferSubData(out.id(), 0, static_cast<GLsizeiptr>(gpu.size() * sizeof(glm::vec4)), gpu.data());
  float worst = 0.0f;
  for (std::size_t i = 0; i < gpu.size(); ++i)
    worst = std::max(worst, glm::length(glm::vec3(gpu[i]) - skinPosition(walker.mesh.vertices[i], skin)));
  EXPECT_LT(worst, 1e-5f);  // metres, at ~3 m from the origin: float rounding only
}

TEST(Metrics, TexelsPerPixelOfAPlaneFacingCameraAndLightByHand) {
  // A 10 m plane seen straight down from 5 m with a 60 degree field of view, the sun overhead:
  // the camera maps the plane affinely, so r is the same everywhere:
  // r = (2 * 5 * tan(30 deg) / 128 pixels) / (10 m / 512 texels) = 2.3094 texels per pixel.
  Scene scene = makeBoxOverPlaneScene();
  scene.staticMeshes.resize(1);  // the plane alone
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{0.0f, 5.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, glm::radians(60.0f)}}});
  scene.finalize();
  const FrameData d = renderAndTrace(scene, LightType::Sun, 128, 128, 512, 0.0);
  const ShadowMetrics m = measureShadows(d.samples, d.truth);
  const double expected = (2.0 * 5.0 * std::tan(glm::radians(30.0)) / 128.0) / (10.0 / 512.0);
  EXPECT_EQ(m.receivers, 128 * 128);
  EXPECT_NEAR(m.texelsPerPixelP05, expected, 0.01 * expected);
  EXPECT_NEAR(m.texelsPerPixelP50, expected, 0.01 * expected);
  EXPECT_EQ(m.undersampled, 0.0);
  EXPECT_EQ(m.mismatch, 0.0);  // nothing casts a shadow, and no acne
}

TEST(Metrics, CountsAndRatesByHand) {
  PixelSamples s;
  s.width = 4;
  s.height = 1;
  s.position.assign(4, glm::vec4(0, 0, 0, 1));
  s.normal.assign(4, glm::vec4(0, 1, 0, 1));
  s.normal[3].w = 0.0f;  // not a receiver
  s.shadow = {{1.0f, 0.5f, 1.0f, 0.0f}, {0.0f, 2.0f, 1.0f, 0.0f}, {1.0f, 4.0f, 1.0f, 0.0f}, {0.0f, 0.1f, 1.0f, 0.0f}};
  const std::vector<Truth> truth = {Truth::Shadowed, Truth::Lit, Truth::Lit, Truth::NotReceiver};
  const ShadowMetrics m = measureShadows(s, truth);
  EXPECT_EQ(m.receivers, 3);
  EXPECT_DOUBLE_EQ(m.falseLit, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.falseShadow, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.mismatch, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.undersampled, 1.0 / 3.0);
  EXPECT_FLOAT_EQ(static_cast<float>(m.texelsPerPixelP50), 2.0f);
  EXPECT_DOUBLE_EQ(m.served, 1.0);
  // Sampling figures cover only the receivers the fitted map served.
  s.shadow[0].z = 0.0f;
  const ShadowMetrics servedOnly = measureShadows(s, truth);
  EXPECT_DOUBLE_EQ(servedOnly.served, 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(servedOnly.undersampled, 0.0);
  EXPECT_DOUBLE_EQ(servedOnly.mismatch, 2.0 / 3.0);
  const ShadowMetrics none = measureShadows(PixelSamples{}, {});
  EXPECT_EQ(none.receivers, 0);
  EXPECT_EQ(none.mismatch, 0.0);
  const ShadowMetrics frames[] = {m, none, m};
  const ShadowMetrics avg = averageOverFrames(frames);
  EXPECT_EQ(avg.receivers, 6);
  EXPECT_DOUBLE_EQ(avg.mismatch, 2.0 / 3.0);
  // Split by N.L (w = 1 + N.L): receiver 0 grazed (N.L 0.1, false-lit), 1 and 2 not (N.L 0.9, 1
  // false-shadow); the written w = 1 reads as N.L 0, grazed.
  s.normal[0].w = 1.1f;
  s.normal[1].w = 1.9f;
  s.normal[2].w = 1.9f;
  const ShadowMetrics split = measureShadows(s, truth);
  EXPECT_EQ(split.grazingReceivers, 1);
  EXPECT_DOUBLE_EQ(split.grazingMismatch, 1.0);
  EXPECT_DOUBLE_EQ(steepMismatch(split), 0.5);
  const ShadowMetrics twice[] = {split, m};
  const ShadowMetrics both = averageOverFrames(twice);
  EXPECT_EQ(both.grazingReceivers, 4);  // m's three receivers are written w = 1: N.L 0
  EXPECT_DOUBLE_EQ(both.grazingMismatch, 3.0 / 4.0);
  EXPECT_DOUBLE_EQ(steepMismatch(both), 0.5);
}

// Two 4 x 1 frames seen by the same camera, clip = (x, y, 0, 1 + z): a point at z = 0.5 and
// x = 1.5 ndc lands on the pixel of that NDC x at view depth 1.5.
TEST(Metrics, TemporalFlipsNeedAPointSeenBeforeWithUnchangedTruth) {
  glm::mat4 clipFromWorld(1.0f);
  clipFromWorld[2][2] = 0.0f;
  clipFromWorld[2][3] = 1.0f;
  auto pointOfPixel = [](int x) { return glm::vec4(1.5f * ((static_cast<float>(x) + 0.5f) / 2.0f - 1.0f), 0.0f, 0.5f, 1.0f); };
  PixelSamples previous;
  previous.width = 4;
  previous.height = 1;
  previous.clipFromWorld = clipFromWorld;
  for (int x = 0; x < 4; ++x) previous.position.push_back(pointOfPixel(x));
  previous.normal.assign(4, glm::vec4(0, 1, 0, 1));
  previous.shadow.assign(4, glm::vec4(1.0f, 1.0f, 1.0f, 0.0f));
  PixelSamples current = previous;
  current.previousPosition = previous.position;
  current.previousShadow.assign(4, glm::vec4(1.0f, 1.0f, 0.0f, 1.0f));  // lit before, a receiver then
  current.shadow[0].x = 0.0f;  // flipped, same point, same truth: counts
  current.shadow[1].x = 0.0f;  // flipped, but the truth changed: not comparable
  current.previousPosition[2].x = 5.0f;  // was off screen: not comparable
  // pixel 3: steady
  const std::vector<Truth> before = {Truth::Lit, Truth::Lit, Truth::Lit, Truth::Lit};
  const std::vector<Truth> after = {Truth::Lit, Truth::Shadowed, Truth::Lit, Truth::Lit};
  ShadowMetrics m = measureShadows(current, after);
  measureTemporalFlips(m, previous, before, current, after);
  EXPECT_EQ(m.temporalComparable, 2);
  EXPECT_DOUBLE_EQ(m.temporalFlips, 0.5);
  EXPECT_DOUBLE_EQ(m.temporalComparableShare, 0.5);
  // Hidden in the previous frame: its pixel saw a nearer surface (depth 1, not 1.5).
  previous.position[0].z = 0.0f;
  measureTemporalFlips(m, previous, before, current, after);
  EXPECT_EQ(m.temporalComparable, 1);
  EXPECT_DOUBLE_EQ(m.temporalFlips, 0.0);
  // No previous frame: nothing to compare.
  current.previousShadow.clear();
  measureTemporalFlips(m, previous, before, current, after);
  EXPECT_EQ(m.temporalComparable, 0);
}

// A scene with the camera of `keys` and a slanted sun, so shadow edges run across the texel grid.
Scene boxSceneWithCamera(std::vector<CameraKey> keys) {
  Scene scene = makeBoxOverPlaneScene();
  scene.cameraPath = CameraPath(std::move(keys));
  scene.sun.wsDirection = glm::normalize(glm::vec3(0.45f, -1.0f, 0.3f));
  return scene;
}

ShadowMetrics flipsBetween(const Scene& scene, const RenderSettings& settings, double t0, double t1) {
  test::TracedRenderer traced(scene, settings);
  const test::TracedFrame first = traced.frame(t0);
  const test::TracedFrame second = traced.frame(t1);
  ShadowMetrics m = measureShadows(second.samples, second.truth);
  measureTemporalFlips(m, first.samples, first.truth, second.samples, second.truth);
  return m;
}

TEST(Metrics, AStaticViewOfAStaticSceneHasNoTemporalFlips) {
  const Scene scene = boxSceneWithCamera({CameraKey{0.0, CameraPose{{0.0f, 9.0f, 5.0f}, {0.0f, 0.0f, 0.0f}, 0.87f}}});
  for (FitTechnique technique : {FitTechnique::SceneBounds, FitTechnique::ShadowedPixels}) {
    const ShadowMetrics m = flipsBetween(scene, test::smallFrame(technique, 128, 128, 512), 0.0, 0.5);
    EXPECT_GT(m.temporalComparableShare, 0.99) << toString(technique);
    EXPECT_EQ(m.temporalFlips, 0.0) << toString(technique);
  }
}

// The camera, close enough that the view holds part of the ground, turns by one pixel's angle
// between t = 0 and t = 1 (and back by t = 2: the path loops).
Scene boxSceneWithOnePixelPan(int height) {
  const glm::vec3 eye(1.0f, 4.0f, 3.5f), target(0.3f, 0.0f, 0.0f);
  const float fov = 0.87f;
  const float angle = fov / static_cast<float>(height);
  const glm::vec3 toTarget = target - eye;
  const glm::vec3 turned(std::cos(angle) * toTarget.x - std::sin(angle) * toTarget.z, toTarget.y,
                         std::sin(angle) * toTarget.x + std::cos(angle) * toTarget.z);
  return boxSceneWithCamera({CameraKey{0.0, CameraPose{eye, target, fov}}, CameraKey{1.0, CameraPose{eye, eye + turned, fov}},
                             CameraKey{2.0, CameraPose{eye, target, fov}}});
}

TEST(Metrics, AOnePixelPanFlipsNothingUnderAStillOrSnappedMapAndSomethingUnderAFreeCrop) {
  const Scene scene = boxSceneWithOnePixelPan(128);
  // basic: the scene fit does not depend on the camera, so the map holds still.
  const ShadowMetrics still = flipsBetween(scene, test::smallFrame(FitTechnique::SceneBounds, 128, 128, 512), 0.0, 1.0);
  EXPECT_GT(still.temporalComparableShare, 0.9);
  EXPECT_EQ(still.temporalFlips, 0.0);
  // fit-visible: the crop follows the view, and its texel grid slides by a fraction of a texel
  // (the deliberately jittered crop).
  RenderSettings free = test::smallFrame(FitTechnique::VisiblePixels, 128, 128, 512);
  free.fit.stabilize = Stabilize::Off;
  const ShadowMetrics moving = flipsBetween(scene, free, 0.0, 1.0);
  EXPECT_GT(moving.temporalComparableShare, 0.9);
  EXPECT_GT(moving.temporalFlips, 0.0);
  // Snapped, the crop's grid jumps by whole texels: the same texels hold the same casters.
  RenderSettings snapped = test::smallFrame(FitTechnique::VisiblePixels, 128, 128, 512);
  snapped.fit.stabilize = Stabilize::Snap;
  const ShadowMetrics stable = flipsBetween(scene, snapped, 0.0, 1.0);
  EXPECT_GT(stable.temporalComparableShare, 0.9);
  EXPECT_EQ(stable.temporalFlips, 0.0);
}

// Skinned geometry moves between frames: its previous positions follow the previous pose, and
// reprojected into the previous frame they land on what that frame saw there.
TEST(Metrics, PreviousPositionsFollowTheSkinning) {
  Scene scene = makeDefaultScene();
  const CameraPose pose = scene.cameraPath.evaluate(2.0);
  scene.cameraPath = CameraPath({CameraKey{0.0, pose}});
  test::TracedRenderer traced(scene, test::smallFrame(FitTechnique::SceneBounds, 640, 360, 1024));
  const test::TracedFrame first = traced.frame(2.0);
  const test::TracedFrame second = traced.frame(2.1);
  const PixelSamples& s = second.samples;
  // How far from `p` the surface the previous frame saw where p projects.
  auto missBy = [&](const glm::vec3& p) {
    const glm::vec4 clip = first.samples.clipFromWorld * glm::vec4(p, 1.0f);
    const int x = static_cast<int>((0.5f + 0.5f * clip.x / clip.w) * static_cast<float>(s.width));
    const int y = static_cast<int>((0.5f - 0.5f * clip.y / clip.w) * static_cast<float>(s.height));
    if (x < 0 || y < 0 || x >= s.width || y >= s.height) return 1e9f;
    return glm::length(glm::vec3(first.samples.position[first.samples.index(x, y)]) - p);
  };
  int staticPixels = 0;
  std::vector<float> misses, missesUnmoved;
  for (std::size_t i = 0; i < s.position.size(); ++i) {
    if (!s.isGeometry(i)) continue;
    const glm::vec3 now(s.position[i]), before(s.previousPosition[i]);
    const float shift = glm::length(now - before);
    if (shift == 0.0f) ++staticPixels;
    if (shift < 0.05f) continue;
    misses.push_back(missBy(before));
    missesUnmoved.push_back(missBy(now));  // what ignoring the motion would give
  }
  EXPECT_GT(staticPixels, s.width * s.height / 2);
  ASSERT_GT(misses.size(), 50u);  // the walker is in view
  auto median = [](std::vector<float> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  // Within about a pixel's footprint there (a few centimetres), and far better than no motion.
  EXPECT_LT(median(misses), 0.04f);
  EXPECT_LT(median(misses), 0.5f * median(missesUnmoved));
}

TEST(Metrics, HigherResolutionLowersMismatchOnTheDefaultScene) {
  const Scene scene = makeDefaultScene();
  for (LightType light : {LightType::Sun, LightType::Spot}) {
    const FrameData low = renderAndTrace(scene, light, 320, 180, 1024, 12.0);
    const FrameData high = renderAndTrace(scene, light, 320, 180, 4096, 12.0);
    const ShadowMetrics a = measureShadows(low.samples, low.truth), b = measureShadows(high.samples, high.truth);
    EXPECT_GT(a.mismatch, b.mismatch) << toString(light);
    EXPECT_GT(b.texelsPerPixelP50, 3.0 * a.texelsPerPixelP50) << toString(light);
    EXPECT_EQ(a.receivers, b.receivers) << toString(light);
  }
}

}  // namespace
}  // namespace shadowfit
