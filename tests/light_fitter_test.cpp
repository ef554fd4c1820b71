// The thesis' frustum fitting (Ch. 3-4) through the LightFitter API: the reduction against a CPU
// min/max bit for bit, the crop T in C++ and GLSL, pancaking, degenerate views, and quality.
#include "reference/ray_scene.hpp"
#include "reference/shadow_metrics.hpp"
#include "render/metrics_pass.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/shapes.hpp"
#include "test_support.hpp"

#include <shadowfit/light_crop.hpp>
#include <shadowfit/light_fitter.hpp>
#include <shadowfit/names.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <random>

namespace shadowfit {
namespace {

RenderSettings fitSettings(FitTechnique technique, ControlSource source, Reduction reduction, int w = 320, int h = 180) {
  RenderSettings s = test::smallFrame(technique, w, h, 1024);
  s.fit.research.source = source;
  s.fit.research.reduction = reduction;
  return s;
}

// The CPU min/max over read-back per-pixel coordinates, in the GPU's own order-preserving bits.
LightBounds cpuBounds(const std::vector<glm::vec4>& control) {
  std::uint32_t lo[3] = {~0u, ~0u, ~0u}, hi[3] = {0u, 0u, 0u};
  LightBounds b;
  for (const glm::vec4& c : control) {
    if (!(c.w > 0.0f)) continue;
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], orderedBitsFromFloat(c[k]));
      hi[k] = std::max(hi[k], orderedBitsFromFloat(c[k]));
    }
    ++b.count;
  }
  for (int k = 0; b.count > 0 && k < 3; ++k) {
    b.min[k] = floatFromOrderedBits(lo[k]);
    b.max[k] = floatFromOrderedBits(hi[k]);
  }
  return b;
}

void expectBitEqual(const LightBounds& a, const LightBounds& b, const std::string& what) {
  EXPECT_EQ(a.count, b.count) << what;
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(orderedBitsFromFloat(a.min[k]), orderedBitsFromFloat(b.min[k])) << what << " min " << k;
    EXPECT_EQ(orderedBitsFromFloat(a.max[k]), orderedBitsFromFloat(b.max[k])) << what << " max " << k;
  }
}

TEST(LightFitter, GpuBoundsEqualCpuMinMaxBitForBitForEveryReductionAndSource) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  for (LightType light : {LightType::Sun, LightType::Spot})
  for (FitTechnique technique : {FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels}) {
    for (double t : {3.0, 12.0}) {
      std::vector<LightBounds> fromTexture, fromDepth;
      for (Reduction reduction : {Reduction::GpuMultiGroup, Reduction::GpuSingleGroup, Reduction::Cpu}) {
        const std::string what = std::string(toString(light)) + " " + toString(technique) + " t " + std::to_string(t) +
                                 " reduction " + std::to_string(static_cast<int>(reduction));
        RenderSettings textureSettings = fitSettings(technique, ControlSource::ControlTexture, reduction);
        RenderSettings depthSettings = fitSettings(technique, ControlSource::CameraDepth, reduction);
        textureSettings.fit.light = depthSettings.fit.light = light;
        // The flat keep test: the receiver's plane comes exact from a triangle in the control
        // pass but from neighbour pixels' rounded depths here, and so keeps other pixels (below).
        textureSettings.fit.research.keepPlane = depthSettings.fit.research.keepPlane = KeepPlane::Flat;
        Renderer textureRenderer(scene, textureSettings);
        textureRenderer.render(t);
        const LightBounds gpu = probe::readBounds(textureRenderer.fitter());
        expectBitEqual(gpu, cpuBounds(test::readRgba32f(textureRenderer.controlTexture(), 320, 180)), "texture " + what);
        fromTexture.push_back(gpu);

        Renderer depthRenderer(scene, depthSettings);
        probe::setKeepReconstructedControl(depthRenderer.fitter(), true);
        depthRenderer.render(t);
        const LightBounds gpuDepth = probe::readBounds(depthRenderer.fitter());
        expectBitEqual(gpuDepth, cpuBounds(test::readRgba32f(probe::reconstructedControl(depthRenderer.fitter()), 320, 180)),
                       "depth " + what);
        fromDepth.push_back(gpuDepth);
        EXPECT_GT(gpu.count, 500u) << what;
      }
      // Every reduction of one source agrees exactly; the two sources agree up to float rounding
      // (the depth source reconstructs positions from a 32-bit depth buffer), which can flip the
      // keep decision of a pixel on the spot frustum's edge and move an extreme by a pixel's worth.
      for (std::size_t i = 1; i < fromTexture.size(); ++i) {
        expectBitEqual(fromTexture[i], fromTexture[0], "texture reductions");
        expectBitEqual(fromDepth[i], fromDepth[0], "depth reductions");
      }
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(fromTexture[0].min[k], fromDepth[0].min[k], 1e-2f) << toString(light) << " " << k;
        EXPECT_NEAR(fromTexture[0].max[k], fromDepth[0].max[k], 1e-2f) << toString(light) << " " << k;
      }
      // The same pixels are kept, S' keep test included, whichever the source, but for those whose
      // depth sits on the keep test's tolerance: the spot's fit-shadowed at t = 3 keeps 1524 from
      // the texture, 1537 from depth with the camera's near plane at 0.02 m and 1552 at 0.0199 m
      // (1/3000 of the scene's diagonal): rounding, not a difference of sources.
      const double countRatio = static_cast<double>(fromDepth[0].count) / static_cast<double>(fromTexture[0].count);
      EXPECT_NEAR(countRatio, 1.0, 0.025) << toString(light) << " " << toString(technique) << " t " << t;
    }
  }
}

// KeepTest::MinMap (one fetch of S''s 3x3 minimum) against the nine-fetch test it replaces, on
// both sources and lights, with the flat keep test: it may keep more pixels (at the map's very
// edge its neighbourhood is clamped wider), never fewer; and in practice the same ones. (Against
// the receiver's plane the minimum stands for the nine at the plane's lowest point, which may keep
// fewer: ReceiverPlaneKeepTest... below measures it.)
TEST(LightFitter, MinMapKeepTestKeepsEveryPixelTheNineFetchTestKeeps) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  for (LightType light : {LightType::Sun, LightType::Spot})
    for (ControlSource source : {ControlSource::CameraDepth, ControlSource::ControlTexture})
      for (double t : {3.0, 12.0}) {
        const std::string what = std::string(toString(light)) + " " + toString(source) + " t " + std::to_string(t);
        std::vector<glm::vec4> kept[2];
        for (KeepTest test : {KeepTest::Neighbourhood, KeepTest::MinMap}) {
          RenderSettings settings = fitSettings(FitTechnique::ShadowedPixels, source, Reduction::GpuMultiGroup);
          settings.fit.light = light;
          settings.fit.research.keepTest = test;
          settings.fit.research.keepPlane = KeepPlane::Flat;
          Renderer renderer(scene, settings);
          probe::setKeepReconstructedControl(renderer.fitter(), true);
          renderer.render(t);
          const GLuint control = source == ControlSource::CameraDepth ? probe::reconstructedControl(renderer.fitter())
                                                                       : renderer.controlTexture();
          kept[test == KeepTest::MinMap] = test::readRgba32f(control, 320, 180);
        }
        std::size_t nine = 0, minMap = 0, lost = 0;
        for (std::size_t i = 0; i < kept[0].size(); ++i) {
          const bool a = kept[0][i].w > 0.0f, b = kept[1][i].w > 0.0f;
          nine += a;
          minMap += b;
          lost += a && !b;
        }
        EXPECT_EQ(lost, 0u) << what;
        EXPECT_GT(nine, 500u) << what;
        EXPECT_LE(minMap, nine + nine / 100) << what;  // the same pixels, but for the map's edge
      }
}

TEST(LightCrop, MapsTheBoundsOntoTheWholeMapAndDepthOntoZeroOne) {
  LightBounds b{{-0.3f, 0.1f, 0.25f}, {0.2f, 0.4f, 0.6f}, 100};
  CropSettings settings;
  settings.paddingTexels = 0.0f;
  settings.tightDepth = true;
  const LightCrop crop = computeLightCrop(b, settings);
  ASSERT_TRUE(crop.fitted);
  const glm::vec3 lo = b.min * crop.scale + crop.bias, hi = b.max * crop.scale + crop.bias;
  EXPECT_NEAR(lo.x, -1.0f, 1e-5f);
  EXPECT_NEAR(lo.y, -1.0f, 1e-5f);
  EXPECT_NEAR(hi.x, 1.0f, 1e-5f);
  EXPECT_NEAR(hi.y, 1.0f, 1e-5f);
  // Depth keeps a 1% margin inside [0, 1].
  EXPECT_GT(lo.z, 0.0f);
  EXPECT_LT(lo.z, 0.02f);
  EXPECT_LT(hi.z, 1.0f);
  EXPECT_GT(hi.z, 0.98f);
  // Padding: p texels of margin on each side of the box.
  settings.paddingTexels = 4.0f;
  const LightCrop padded = computeLightCrop(b, settings);
  const float loX = b.min.x * padded.scale.x + padded.bias.x;
  EXPECT_NEAR((loX + 1.0f) * 0.5f * static_cast<float>(settings.resolution), 4.0f, 1e-2f);
  // No pixels: the identity, the scene fit.
  const LightCrop none = computeLightCrop(LightBounds{}, settings);
  EXPECT_FALSE(none.fitted);
  EXPECT_EQ(none.scale, glm::vec3(1.0f));
  EXPECT_EQ(none.bias, glm::vec3(0.0f));
  // A box thinner than a texel is padded to the minimum extent; no infinity.
  const LightCrop thin = computeLightCrop(LightBounds{glm::vec3(0.5f), glm::vec3(0.5f), 1}, settings);
  EXPECT_TRUE(std::isfinite(thin.scale.x) && std::isfinite(thin.scale.z));
  EXPECT_LE(thin.scale.x, 2.0f / settings.minExtent + 1e-3f);
}

TEST(LightCrop, GlslAndCppComputeTheSameCrop) {
  test::glContext();
  std::mt19937 random(7);
  std::uniform_real_distribution<float> u(-1.2f, 1.2f), z(0.0f, 1.0f);
  for (bool tight : {false, true}) {
    LightFitSettings fitSettings;
    fitSettings.technique = FitTechnique::VisiblePixels;
    fitSettings.depthRange = tight ? DepthRange::Tight : DepthRange::Scene;
    fitSettings.shadowResolution = 2048;
    fitSettings.stabilize = Stabilize::Off;  // the mirror is of the free crop
    LightFitter fitter(fitSettings);
    for (int i = 0; i < 20; ++i) {
      LightBounds b;
      const glm::vec3 p(u(random), u(random), z(random)), q(u(random), u(random), z(random));
      b.min = glm::min(p, q);
      b.max = glm::max(p, q);
      b.count = i == 0 ? 0u : static_cast<std::uint32_t>(i);
      probe::fitBounds(fitter, b);
      const LightCrop gpu = probe::readCrop(fitter);
      const LightCrop cpu = computeLightCrop(b, cropSettings(fitter.settings()));
      EXPECT_EQ(gpu.fitted, cpu.fitted);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(gpu.scale[k], cpu.scale[k], 1e-5f * std::abs(cpu.scale[k])) << i << " scale " << k;
        EXPECT_NEAR(gpu.bias[k], cpu.bias[k], 1e-5f * std::max(1.0f, std::abs(cpu.bias[k]))) << i << " bias " << k;
      }
    }
  }
}

// Stabilize::Snap: the snapped crop's texel grid in the frame it is fixed in (the sun's rotation
// frame in world units, the spot's NDC): texel size and the map's lower-left corner per axis.
struct SnappedGrid {
  glm::dvec2 texel, corner;
};

SnappedGrid gridOf(const LightCrop& crop, const LightTransform& sceneFit, int resolution) {
  const glm::dmat4 P(sceneFit.clipFromLight), V(sceneFit.lightFromWorld);
  SnappedGrid g;
  for (int a = 0; a < 2; ++a) {
    const double A = sceneFit.perspective ? 1.0 : P[a][a];
    const double B = sceneFit.perspective ? 0.0 : P[a][a] * V[3][a] + P[3][a];
    const double n = (-1.0 - static_cast<double>(crop.bias[a])) / static_cast<double>(crop.scale[a]);  // fitted -1
    g.corner[a] = (n - B) / A;
    g.texel[a] = 2.0 / (A * static_cast<double>(crop.scale[a]) * resolution);
  }
  return g;
}

// The box of world points in the scene fit's light coordinates (as the reduction reports them).
LightBounds boundsOf(const std::vector<glm::vec3>& wsPoints, const LightTransform& sceneFit) {
  LightBounds b;
  b.min = glm::vec3(1e30f);
  b.max = glm::vec3(-1e30f);
  for (const glm::vec3& p : wsPoints) {
    const glm::vec4 clip = sceneFit.clipFromWorld() * glm::vec4(p, 1.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    b.min = glm::min(b.min, ndc);
    b.max = glm::max(b.max, ndc);
  }
  b.count = static_cast<std::uint32_t>(wsPoints.size());
  return b;
}

std::vector<glm::vec3> boxCorners(const glm::vec3& lo, const glm::vec3& hi) {
  std::vector<glm::vec3> corners;
  for (int i = 0; i < 8; ++i) corners.emplace_back(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z);
  return corners;
}

bool isWhole(double v) { return std::abs(v - std::round(v)) < 2e-3; }

TEST(Stabilize, SnappedCropsSitOnAGridFixedInTheLightsFrameAndHoldTheirKeptBox) {
  test::glContext();
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);  // the library's clip space, as an engine sets it
  for (LightType type : {LightType::Sun, LightType::Spot}) {
    Light light;
    light.type = type;
    light.wsDirection = glm::normalize(glm::vec3(0.4f, -1.0f, 0.25f));
    light.wsPosition = -12.0f * light.wsDirection;
    light.outerHalfAngle = 0.7f;
    LightFitSettings settings;
    settings.technique = FitTechnique::VisiblePixels;
    settings.shadowResolution = 1024;
    settings.stabilize = Stabilize::Snap;  // (with Off, every grid check here fails)
    LightFitter fitter(settings);
    const float pad = cropSettings(fitter.settings()).paddingTexels;
    std::vector<SnappedGrid> grids;
    // The scene's bounds move (a walker extends them), the kept pixels slide by a fraction of a
    // texel: every frame's grid is the same ladder step, its corner a whole number of texels from
    // the frame's origin.
    for (int frame = 0; frame < 4; ++frame) {
      const float f = static_cast<float>(frame);
      const Aabb scene{glm::vec3(-10.0f - 0.7f * f, -1.0f, -10.0f), glm::vec3(10.0f, 4.0f + 0.3f * f, 10.0f)};
      const LightTransform sceneFit = fitToSceneBounds(light, scene, settings.shadowResolution);
      fitter.beginFrame(sceneFit, glm::mat4(1.0f));
      const glm::vec3 slide = 0.0037f * static_cast<float>(frame) * glm::vec3(1.0f, 0.0f, 0.6f);
      const LightBounds kept = boundsOf(boxCorners(glm::vec3(-2.0f, 0.0f, -1.5f) + slide, glm::vec3(1.0f, 1.0f, 2.0f) + slide), sceneFit);
      probe::fitBounds(fitter, kept);
      const LightCrop crop = probe::readCrop(fitter);
      ASSERT_TRUE(crop.fitted) << toString(type);
      const SnappedGrid g = gridOf(crop, sceneFit, settings.shadowResolution);
      for (int a = 0; a < 2; ++a) {
        EXPECT_TRUE(isWhole(std::log2(g.texel[a]) * SHADOWFIT_SNAP_STEPS_PER_OCTAVE)) << toString(type) << " texel " << g.texel[a];
        EXPECT_TRUE(isWhole(g.corner[a] / g.texel[a])) << toString(type) << " corner " << g.corner[a] / g.texel[a];
        // The kept box with the padding stays inside the map.
        const float lo = kept.min[a] * crop.scale[a] + crop.bias[a], hi = kept.max[a] * crop.scale[a] + crop.bias[a];
        EXPECT_GE(lo, -1.0f + 2.0f * pad / 1024.0f - 1e-4f) << toString(type);
        EXPECT_LE(hi, 1.0f - 2.0f * pad / 1024.0f + 1e-4f) << toString(type);
      }
      grids.push_back(g);
    }
    for (const SnappedGrid& g : grids)
      for (int a = 0; a < 2; ++a) EXPECT_NEAR(g.texel[a], grids.front().texel[a], 1e-6 * grids.front().texel[a]) << toString(type);
  }
}

TEST(Stabilize, TheLadderCoarsensAtOnceAndRefinesOnlyWhenTwoStepsFit) {
  test::glContext();
  LightFitSettings settings;
  settings.technique = FitTechnique::VisiblePixels;
  settings.shadowResolution = 1024;
  settings.stabilize = Stabilize::Snap;
  LightFitter fitter(settings);
  auto scaleFor = [&](float halfWidth) {
    LightBounds b;
    b.min = glm::vec3(0.1f - halfWidth, -0.2f - halfWidth, 0.2f);
    b.max = glm::vec3(0.1f + halfWidth, -0.2f + halfWidth, 0.6f);
    b.count = 10;
    probe::fitBounds(fitter, b);
    return probe::readCrop(fitter).scale.x;
  };
  const float wide = scaleFor(0.30f);
  EXPECT_EQ(scaleFor(0.30f * 0.97f), wide);  // less than a step finer: kept
  const float narrow = scaleFor(0.30f * 0.6f);
  EXPECT_GT(narrow, 1.5f * wide);            // far finer: refined
  EXPECT_EQ(scaleFor(0.30f), wide);          // back: coarser at once, the same step
  // A box as wide as the scene fit: its own grid, never a coarser step.
  LightBounds whole;
  whole.min = glm::vec3(-1.0f, -1.0f, 0.2f);
  whole.max = glm::vec3(1.0f, 1.0f, 0.6f);
  whole.count = 10;
  probe::fitBounds(fitter, whole);
  EXPECT_EQ(probe::readCrop(fitter).scale.x, 1.0f);
  EXPECT_EQ(probe::readCrop(fitter).bias.x, 0.0f);
  // Off recomputes the crop freely: the same as the C++ mirror of the fit.
  settings.stabilize = Stabilize::Off;
  LightFitter free(settings);
  LightBounds b;
  b.min = glm::vec3(-0.2f, -0.1f, 0.2f);
  b.max = glm::vec3(0.3f, 0.2f, 0.6f);
  b.count = 10;
  probe::fitBounds(free, b);
  EXPECT_NEAR(probe::readCrop(free).scale.x, computeLightCrop(b, cropSettings(free.settings())).scale.x, 1e-5f);
}

struct Quality {
  ShadowMetrics metrics;
  LightCrop crop;
};

Quality measure(const Scene& scene, RenderSettings settings, const std::vector<double>& times) {
  test::TracedRenderer traced(scene, settings);
  const ShadowMetrics metrics = traced.measure(times);
  return Quality{metrics, probe::readCrop(traced.renderer().fitter())};
}

// fit-counted's grid against a CPU scatter of the same pixels' light coordinates (the reduction's
// read-back control texels: sky texels are all zero): per cell the nearest and the farthest
// depth, bit for bit.
TEST(LightFitter, CasterGridHoldsTheNearestAndFarthestVisibleDepthPerCellAsACpuScatter) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  for (LightType light : {LightType::Sun, LightType::Spot}) {
    RenderSettings settings = fitSettings(FitTechnique::CountedPixels, ControlSource::CameraDepth, Reduction::GpuMultiGroup);
    settings.fit.light = light;
    Renderer renderer(scene, settings);
    probe::setKeepReconstructedControl(renderer.fitter(), true);
    renderer.render(12.0);
    const int n = probe::coarseResolution(renderer.fitter().settings());
    const auto cells = static_cast<std::size_t>(n) * static_cast<std::size_t>(n);
    std::vector<std::uint32_t> grid(2 * cells);  // rows of n nearest, then n farthest
    glGetTextureImage(probe::casterGrid(renderer.fitter()), 0, GL_RED_INTEGER, GL_UNSIGNED_INT,
                      static_cast<GLsizei>(grid.size() * sizeof(std::uint32_t)), grid.data());
    std::vector<std::uint32_t> cpuNearest(cells, 0xFFFFFFFFu), cpuFarthest(cells, 0u);
    for (const glm::vec4& c : test::readRgba32f(probe::reconstructedControl(renderer.fitter()), 320, 180)) {
      if (c.x == 0.0f && c.y == 0.0f && c.z == 0.0f) continue;  // sky
      if (!(std::abs(c.x) <= 1.0f && std::abs(c.y) <= 1.0f)) continue;  // outside the light
      const int cx = std::clamp(static_cast<int>(std::floor((c.x * 0.5f + 0.5f) * static_cast<float>(n))), 0, n - 1);
      const int cy = std::clamp(static_cast<int>(std::floor((c.y * 0.5f + 0.5f) * static_cast<float>(n))), 0, n - 1);
      const std::size_t cell = static_cast<std::size_t>(cy) * static_cast<std::size_t>(n) + static_cast<std::size_t>(cx);
      const std::uint32_t bits = std::bit_cast<std::uint32_t>(std::max(c.z, 0.0f));
      cpuNearest[cell] = std::min(cpuNearest[cell], bits);
      cpuFarthest[cell] = std::max(cpuFarthest[cell], bits);
    }
    std::size_t filled = 0, differ = 0;
    for (std::size_t y = 0; y < static_cast<std::size_t>(n); ++y)
      for (std::size_t x = 0; x < static_cast<std::size_t>(n); ++x) {
        const std::size_t cell = y * static_cast<std::size_t>(n) + x, row = y * 2 * static_cast<std::size_t>(n);
        filled += grid[row + x] != 0xFFFFFFFFu;
        differ += grid[row + x] != cpuNearest[cell] || grid[row + static_cast<std::size_t>(n) + x] != cpuFarthest[cell];
      }
    EXPECT_GT(filled, 1000u) << toString(light);
    EXPECT_EQ(differ, 0u) << toString(light) << ": of " << filled << " filled cells";
  }
}

// A caster and its receiver both in the camera's view, the caster's light-facing side too (the box
// over the plane, its top lit by the sun straight above and seen by the camera): fit-counted keeps
// every receiver fit-shadowed keeps, so its rectangle holds S''s to within an S' texel; and it
// reaches beyond by at most the spread of its pair cells (casterSpreadCells(), plus a spread
// block of 4 cells for the blocks' alignment, plus a texel).
TEST(LightFitter, CountedFitMatchesShadowedFitWhenTheCameraSeesTheCaster) {
  test::glContext();
  const Scene scene = makeBoxOverPlaneScene();
  LightBounds bounds[2];
  int coarse = 0, spread = 0;
  for (FitTechnique technique : {FitTechnique::ShadowedPixels, FitTechnique::CountedPixels}) {
    Renderer renderer(scene, fitSettings(technique, ControlSource::CameraDepth, Reduction::GpuMultiGroup));
    renderer.render(0.0);
    bounds[technique == FitTechnique::CountedPixels] = probe::readBounds(renderer.fitter());
    coarse = probe::coarseResolution(renderer.fitter().settings());
    spread = probe::casterSpreadCells(renderer.fitter().settings());
  }
  const float texel = 2.0f / static_cast<float>(coarse);  // one S' texel in scene-fit NDC
  ASSERT_GT(bounds[0].count, 100u);
  ASSERT_GT(bounds[1].count, bounds[0].count / 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_LE(bounds[1].min[k], bounds[0].min[k] + texel) << k;
    EXPECT_GE(bounds[1].max[k], bounds[0].max[k] - texel) << k;
    EXPECT_GE(bounds[1].min[k], bounds[0].min[k] - static_cast<float>(spread + 5) * texel) << k;
    EXPECT_LE(bounds[1].max[k], bounds[0].max[k] + static_cast<float>(spread + 5) * texel) << k;
  }
}

TEST(LightFitter, CasterInFrontOfTheTightNearPlaneStillCasts) {
  // Looking down at the ground under the cube from below it: the cube is out of view, so the
  // tight depth range starts at the ground and the cube lies in front of the near plane.
  const Scene scene = [] {
    Scene s = makeBoxOverPlaneScene();
    s.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{0.0f, 0.8f, 1.6f}, {0.0f, 0.0f, 0.0f}, glm::radians(40.0f)}}});
    return s;
  }();
  RenderSettings settings = fitSettings(FitTechnique::VisiblePixels, ControlSource::CameraDepth, Reduction::GpuMultiGroup, 200, 200);
  settings.fit.depthRange = DepthRange::Tight;
  test::TracedRenderer traced(scene, settings);
  const test::TracedFrame f = traced.frame(0.0);
  const PixelSamples& samples = f.samples;
  const std::vector<Truth>& truth = f.truth;
  const LightBounds bounds = probe::readBounds(traced.renderer().fitter());
  EXPECT_LT(bounds.max.z - bounds.min.z, 0.05f) << "the visible depth range should be thin: only the ground";
  int shadowed = 0, shadowedInTest = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (truth[i] != Truth::Shadowed) continue;
    ++shadowed;
    shadowedInTest += samples.shadow[i].x < 0.5f ? 1 : 0;
  }
  EXPECT_GT(shadowed, 1000);
  EXPECT_GT(shadowedInTest, shadowed * 97 / 100);
  EXPECT_LT(measureShadows(samples, truth).mismatch, 0.01);
}

TEST(LightFitter, RecentLayersTrailTheFramesWithoutWaitingAndCatchUp) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  Renderer renderer(scene, fitSettings(FitTechnique::ShadowedPixels, ControlSource::CameraDepth, Reduction::GpuMultiGroup));
  renderer.render(12.0);
  // The first call only queues a copy (nothing finished earlier); once the GPU is done with it the
  // next call returns that frame's crop, the one readCrop() reads with a wait.
  EXPECT_FALSE(renderer.fitter().recentLayers().has_value());
  glFinish();
  const std::optional<std::vector<LightLayer>> recent = renderer.fitter().recentLayers();
  ASSERT_TRUE(recent.has_value());
  ASSERT_EQ(recent->size(), 1u);
  const LightCrop exact = probe::readCrop(renderer.fitter());
  EXPECT_TRUE(recent->front().crop.fitted);
  EXPECT_EQ(recent->front().crop.scale, exact.scale);
  EXPECT_EQ(recent->front().crop.bias, exact.bias);
}

TEST(LightFitter, DegenerateViewsFallBackWithoutNaN) {
  struct View {
    const char* name;
    CameraPose camera;
    glm::vec3 sun;
  };
  const glm::vec3 lowSun = glm::normalize(glm::vec3(-0.75f, -0.5f, 0.35f));
  const std::vector<View> views = {
      {"sky only", {{0.0f, 2.0f, 0.0f}, {0.0f, 50.0f, 1.0f}, glm::radians(40.0f)}, lowSun},
      {"open ground, nothing shadowed", {{60.0f, 1.5f, 60.0f}, {62.0f, 0.0f, 62.0f}, glm::radians(30.0f)}, lowSun},
      {"light parallel to the view", {{10.0f, 10.0f, 10.0f}, {0.0f, 0.0f, 2.0f}, glm::radians(50.0f)},
       glm::normalize(glm::vec3(-10.0f, -10.0f, -8.0f))},
      {"camera inside the bounds, in a column", {{-3.75f, 2.0f, -6.0f}, {-3.75f, 2.0f, 0.0f}, glm::radians(50.0f)}, lowSun},
      {"one pixel: the far tip of the scene", {{0.0f, 0.3f, 400.0f}, {0.0f, 0.3f, 0.0f}, glm::radians(0.2f)}, lowSun},
  };
  for (const View& v : views) {
    Scene scene = makeDefaultScene();
    scene.cameraPath = CameraPath({CameraKey{0.0, v.camera}});
    scene.sun.wsDirection = v.sun;
    for (FitTechnique technique : {FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels})
    for (Stabilize stabilize : {Stabilize::Off, Stabilize::Snap}) {
      RenderSettings settings = fitSettings(technique, ControlSource::CameraDepth, Reduction::GpuMultiGroup, 128, 72);
      settings.fit.depthRange = DepthRange::Tight;
      settings.fit.stabilize = stabilize;
      test::glContext();
      Renderer renderer(scene, settings);
      renderer.render(0.0);
      renderer.render(0.0);  // Snap: a second frame starts from the first one's ladder step
      const LightCrop crop = probe::readCrop(renderer.fitter());
      for (int k = 0; k < 3; ++k) {
        EXPECT_TRUE(std::isfinite(crop.scale[k]) && crop.scale[k] > 0.0f) << v.name << " scale " << k << " " << toString(stabilize);
        EXPECT_TRUE(std::isfinite(crop.bias[k])) << v.name << " bias " << k << " " << toString(stabilize);
      }
      const LightBounds bounds = probe::readBounds(renderer.fitter());
      if (bounds.count == 0) {
        EXPECT_FALSE(crop.fitted) << v.name << ": no pixels must mean the scene fit";
      }
      const Image image = renderer.readColor();
      EXPECT_EQ(image.rgba.size(), static_cast<std::size_t>(128 * 72 * 4)) << v.name;
    }
  }
}

// KeepPlane::Receiver against the thesis' flat test, on the default scene's point light and
// spot (Embree truth): ground lit at a grazing angle is no longer kept, so the fit keeps fewer
// pixels, its texels get finer, and the shadows come out no worse. Both keep tests, nine
// fetches and the minimum, keep about the same pixels against the plane.
TEST(LightFitter, ReceiverPlaneKeepTestLeavesOutLitGrazingGroundAndMeasuresNoWorse) {
  const Scene scene = makeDefaultScene();
  const std::vector<double> times = {2.0, 12.0};
  for (LightType light : {LightType::Point, LightType::Spot}) {
    auto settings = [&](KeepPlane plane, KeepTest test) {
      RenderSettings s = fitSettings(FitTechnique::ShadowedPixels, ControlSource::CameraDepth, Reduction::GpuMultiGroup, 480, 270);
      s.fit.shadowResolution = 512;
      s.fit.light = light;
      s.fit.research.keepPlane = plane;
      s.fit.research.keepTest = test;
      return s;
    };
    const Quality flat = measure(scene, settings(KeepPlane::Flat, KeepTest::MinMap), times);
    const Quality receiver = measure(scene, settings(KeepPlane::Receiver, KeepTest::MinMap), times);
    const Quality nine = measure(scene, settings(KeepPlane::Receiver, KeepTest::Neighbourhood), times);
    const char* name = toString(light);
    EXPECT_LT(receiver.metrics.served, 0.9 * flat.metrics.served) << name;
    EXPECT_GT(receiver.metrics.texelsPerPixelP50, flat.metrics.texelsPerPixelP50) << name;
    EXPECT_LT(receiver.metrics.mismatch, flat.metrics.mismatch) << name;
    EXPECT_NEAR(nine.metrics.served, receiver.metrics.served, 0.05) << name;
    std::printf("%s: served %.3f -> %.3f (nine %.3f), mismatch %.4f%% -> %.4f%% (nine %.4f%%)\n", name, flat.metrics.served,
                receiver.metrics.served, nine.metrics.served, 100.0 * flat.metrics.mismatch, 100.0 * receiver.metrics.mismatch,
                100.0 * nine.metrics.mismatch);
  }
}

TEST(LightFitter, FitsImproveQualityOnTheDefaultSceneAsTheThesisClaims) {
  const Scene scene = makeDefaultScene();
  const std::vector<double> times = {2.0, 8.0, 12.0, 17.0};
  for (LightType light : {LightType::Sun, LightType::Spot}) {
    auto settings = [&](FitTechnique technique) {
      RenderSettings s = fitSettings(technique, ControlSource::CameraDepth, Reduction::GpuMultiGroup, 480, 270);
      s.fit.shadowResolution = 2048;
      s.fit.light = light;
      return s;
    };
    const Quality basic = measure(scene, settings(FitTechnique::SceneBounds), times);
    const Quality visible = measure(scene, settings(FitTechnique::VisiblePixels), times);
    const Quality shadowed = measure(scene, settings(FitTechnique::ShadowedPixels), times);
    const char* name = toString(light);
    EXPECT_LT(visible.metrics.mismatch, basic.metrics.mismatch) << name;
    EXPECT_LE(shadowed.metrics.mismatch, visible.metrics.mismatch) << name;
    EXPECT_GT(visible.metrics.texelsPerPixelP50, basic.metrics.texelsPerPixelP50) << name;
    EXPECT_GT(shadowed.metrics.texelsPerPixelP50, visible.metrics.texelsPerPixelP50) << name;
    EXPECT_EQ(basic.metrics.served, 1.0) << name;
    EXPECT_GT(shadowed.metrics.served, 0.0) << name;
  }
}

}  // namespace
}  // namespace shadowfit
