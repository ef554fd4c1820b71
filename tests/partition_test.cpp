// Shadow-map sets (K layers of one light): depth partitions (SDSM and the thesis' fit inside each)
// reduced on the GPU against a CPU min/max of the read-back samples, split schemes, which layer
// serves which receiver, pancaking per partition, stable cascades, degenerate views and quality.
#include "reference/shadow_metrics.hpp"
#include "render/metrics_pass.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/shapes.hpp"
#include "test_support.hpp"

#include <shadowfit/light_fitter.hpp>
#include <shadowfit/partitions.hpp>
#include <shadowfit/shadow_filter.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>

namespace shadowfit {
namespace {

RenderSettings setSettings(FitTechnique technique, int partitions, int w = 320, int h = 180) {
  RenderSettings s = test::smallFrame(technique, w, h, 512);
  s.fit.partitions = partitions;
  return s;
}

// The partition of a kept control texel with view depth `depth`, from the splits the GPU used.
int partitionOf(float depth, const std::vector<LightLayer>& layers) {
  int layer = 0;
  for (std::size_t k = 0; k + 1 < layers.size(); ++k)
    if (depth >= layers[k].farSplit) layer = static_cast<int>(k) + 1;
  return layer;
}

void expectFinite(const LightCrop& crop, const std::string& what) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_TRUE(std::isfinite(crop.scale[c])) << what << " scale " << c;
    EXPECT_TRUE(std::isfinite(crop.bias[c])) << what << " bias " << c;
  }
}

TEST(Partitions, OneReductionsBoundsEqualTheCpuMinMaxOfEachPartitionsSamples) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  for (FitTechnique technique : {FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels}) {
    for (int partitions : {2, 4, 8}) {
      const std::string what = std::string(toString(technique)) + " K=" + std::to_string(partitions);
      RenderSettings settings = setSettings(technique, partitions);
      settings.fit.research.layout = PartitionLayout::Depth;  // the tiles' boxes are checked below
      Renderer renderer(scene, settings);
      probe::setKeepReconstructedControl(renderer.fitter(), true);
      renderer.render(8.0);
      const std::vector<glm::vec4> control = test::readRgba32f(probe::reconstructedControl(renderer.fitter()), 320, 180);
      const std::vector<LightLayer> layers = probe::readLayers(renderer.fitter());
      ASSERT_EQ(layers.size(), static_cast<std::size_t>(partitions)) << what;

      // The range: the view depths of the kept pixels (w > 0).
      std::uint32_t rangeLo = ~0u, rangeHi = 0u, rangeCount = 0u;
      std::vector<std::array<std::uint32_t, 7>> cpu(layers.size(), {~0u, ~0u, ~0u, 0u, 0u, 0u, 0u});
      for (const glm::vec4& c : control) {
        if (!(c.w > 0.0f)) continue;
        rangeLo = std::min(rangeLo, orderedBitsFromFloat(c.w));
        rangeHi = std::max(rangeHi, orderedBitsFromFloat(c.w));
        ++rangeCount;
        std::array<std::uint32_t, 7>& b = cpu[static_cast<std::size_t>(partitionOf(c.w, layers))];
        for (int k = 0; k < 3; ++k) {
          b[static_cast<std::size_t>(k)] = std::min(b[static_cast<std::size_t>(k)], orderedBitsFromFloat(c[k]));
          b[static_cast<std::size_t>(k + 3)] = std::max(b[static_cast<std::size_t>(k + 3)], orderedBitsFromFloat(c[k]));
        }
        ++b[6];
      }
      const LightBounds range = probe::readDepthRange(renderer.fitter());
      EXPECT_EQ(range.count, rangeCount) << what;
      EXPECT_EQ(orderedBitsFromFloat(range.min.x), rangeLo) << what;
      EXPECT_EQ(orderedBitsFromFloat(range.max.x), rangeHi) << what;
      int nonEmpty = 0;
      for (std::size_t k = 0; k < layers.size(); ++k) {
        const LightBounds gpu = probe::readBounds(renderer.fitter(), static_cast<int>(k));
        EXPECT_EQ(gpu.count, cpu[k][6]) << what << " layer " << k;
        EXPECT_EQ(layers[k].used, gpu.count > 0) << what << " layer " << k;
        if (gpu.count == 0) continue;
        ++nonEmpty;
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(orderedBitsFromFloat(gpu.min[c]), cpu[k][static_cast<std::size_t>(c)]) << what << " layer " << k;
          EXPECT_EQ(orderedBitsFromFloat(gpu.max[c]), cpu[k][static_cast<std::size_t>(c + 3)]) << what << " layer " << k;
        }
      }
      EXPECT_GE(nonEmpty, technique == FitTechnique::VisiblePixels ? partitions : 1) << what;
    }
  }
}

TEST(Partitions, LightSpaceTilesSplitTheKeptBoxAndTheAdaptiveFitUsesOneLayout) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  for (double t : {5.0, 17.0}) {
    for (int partitions : {2, 4, 8}) {
      const std::string what = "t=" + std::to_string(t) + " K=" + std::to_string(partitions);
      RenderSettings settings = setSettings(FitTechnique::ShadowedPixels, partitions);
      Renderer renderer(scene, settings);
      probe::setKeepReconstructedControl(renderer.fitter(), true);
      renderer.render(t);
      const std::vector<glm::vec4> control = test::readRgba32f(probe::reconstructedControl(renderer.fitter()), 320, 180);
      // The kept box, bit for bit against the CPU.
      Aabb cpu;
      std::uint32_t kept = 0;
      for (const glm::vec4& c : control)
        if (c.w > 0.0f) cpu.extend(glm::vec3(c)), ++kept;
      const LightBounds box = probe::readKeptBounds(renderer.fitter());
      ASSERT_EQ(box.count, kept) << what;
      EXPECT_EQ(box.min, cpu.min) << what;
      EXPECT_EQ(box.max, cpu.max) << what;
      // The tiles hold every kept pixel once, inside the kept box, and together span it.
      Aabb tiles;
      std::uint32_t inTiles = 0;
      for (int k = 0; k < partitions; ++k) {
        const LightBounds tile = probe::readTileBounds(renderer.fitter(), k);
        inTiles += tile.count;
        if (tile.count == 0) continue;
        EXPECT_TRUE(glm::all(glm::greaterThanEqual(tile.min, box.min)) && glm::all(glm::lessThanEqual(tile.max, box.max)))
            << what << " tile " << k;
        tiles.extend(tile.min);
        tiles.extend(tile.max);
      }
      EXPECT_EQ(inTiles, kept) << what;
      EXPECT_EQ(tiles.min, box.min) << what;
      EXPECT_EQ(tiles.max, box.max) << what;
      // The crops are those of the layout the fit chose, box for box.
      const bool usesTiles = probe::readUsesTiles(renderer.fitter());
      const std::vector<LightLayer> layers = probe::readLayers(renderer.fitter());
      for (int k = 0; k < partitions; ++k) {
        const LightBounds chosen = usesTiles ? probe::readTileBounds(renderer.fitter(), k) : probe::readBounds(renderer.fitter(), k);
        EXPECT_EQ(layers[static_cast<std::size_t>(k)].bounds.count, chosen.count) << what << " layer " << k;
        EXPECT_EQ(layers[static_cast<std::size_t>(k)].used, chosen.count > 0) << what << " layer " << k;
      }
    }
  }
}

TEST(Partitions, SplitsAreMonotonicAndCoverTheReducedRange) {
  for (int count = 1; count <= kMaxLayers; ++count) {
    for (const glm::vec2 range : {glm::vec2(0.5f, 80.0f), glm::vec2(3.0f, 3.001f), glm::vec2(0.02f, 400.0f)}) {
      float previous = range.x;
      for (int k = 0; k < count; ++k) {
        const float split = logPartitionSplit(range.x, range.y, k, count);
        EXPECT_GE(split, previous) << count << " " << k;
        previous = split;
      }
      EXPECT_EQ(previous, range.y) << "the last partition ends at the range's far end";
      // Logarithmic: every partition has the same far/near ratio.
      if (count > 1) {
        const float ratio = logPartitionSplit(range.x, range.y, 0, count) / range.x;
        EXPECT_NEAR(logPartitionSplit(range.x, range.y, 1, count) / logPartitionSplit(range.x, range.y, 0, count), ratio,
                    1e-3f * ratio);
      }
    }
    for (float lambda : {0.0f, 0.5f, 1.0f}) {
      const std::vector<float> splits = practicalSplits(0.1f, 100.0f, count, lambda);
      ASSERT_EQ(splits.size(), static_cast<std::size_t>(count));
      for (std::size_t k = 1; k < splits.size(); ++k) EXPECT_GT(splits[k], splits[k - 1]);
      EXPECT_EQ(splits.back(), 100.0f);
      if (lambda == 0.0f) {
        EXPECT_NEAR(splits.front(), 0.1f + 99.9f / static_cast<float>(count), 1e-3f);
      }
      if (lambda == 1.0f) {
        EXPECT_NEAR(splits.front(), 0.1f * std::pow(1000.0f, 1.0f / static_cast<float>(count)), 1e-3f);
      }
    }
  }
}

TEST(Partitions, EveryKeptReceiverIsServedByOneLayerThatHoldsIt) {
  const Scene scene = makeDefaultScene();
  for (FitTechnique technique : {FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels, FitTechnique::Cascades}) {
    const std::string what = toString(technique);
    RenderSettings settings = setSettings(technique, 4);
    test::TracedRenderer traced(scene, settings);
    probe::setKeepReconstructedControl(traced.renderer().fitter(), true);
    const test::TracedFrame f = traced.frame(8.0);
    const std::vector<LightLayer> layers = probe::readLayers(traced.renderer().fitter());
    const std::vector<glm::vec4> control =
        analysesView(traced.renderer().fitter().settings()) ? test::readRgba32f(probe::reconstructedControl(traced.renderer().fitter()), 320, 180)
                                                  : std::vector<glm::vec4>();
    const LightTransform& sceneFit = traced.renderer().lightTransform();
    const glm::mat4 clipFromWorld = sceneFit.clipFromWorld();
    int served = 0, unserved = 0;
    for (std::size_t i = 0; i < f.samples.position.size(); ++i) {
      if (!f.samples.isReceiver(i)) continue;
      const int layer = f.samples.layer(i);
      EXPECT_EQ(layer >= 0, f.samples.isServed(i));
      if (layer < 0) {
        ++unserved;
        if (!control.empty()) {
          // Metrics rows are top-down, the control copy's bottom-up.
          const std::size_t x = i % 320, y = i / 320;
          EXPECT_FALSE(control[(179 - y) * 320 + x].w > 0.0f) << what << ": a kept pixel no layer serves";
        }
        continue;
      }
      ++served;
      ASSERT_LT(layer, 4);
      ASSERT_TRUE(layers[static_cast<std::size_t>(layer)].used) << what;
      const glm::vec4 clip = clipFromWorld * glm::vec4(glm::vec3(f.samples.position[i]), 1.0f);
      const glm::vec3 base = glm::vec3(clip) / clip.w;
      const LightCrop& crop = layers[static_cast<std::size_t>(layer)].crop;
      const glm::vec3 fitted = base * crop.scale + crop.bias;
      EXPECT_LE(std::max(std::abs(fitted.x), std::abs(fitted.y)), 1.0f + 1e-3f) << what << " layer " << layer;
    }
    EXPECT_GT(served, technique == FitTechnique::ShadowedPixels ? 2000 : 10000) << what;
    if (technique != FitTechnique::ShadowedPixels) {
      EXPECT_EQ(unserved, 0) << what;
    }
  }
}

TEST(Partitions, BlendBandMixesLayersOnlyNearALayersEdge) {
  const Scene scene = makeDefaultScene();
  RenderSettings settings = setSettings(FitTechnique::Cascades, 4);
  settings.fit.filter = *ShadowFilter::parse("pcf3");
  test::TracedRenderer plain(scene, settings);
  const test::TracedFrame a = plain.frame(8.0);
  settings.fit.layerBlend = 0.3f;
  test::TracedRenderer blended(scene, settings);
  const test::TracedFrame b = blended.frame(8.0);
  const std::vector<LightLayer> layers = probe::readLayers(blended.renderer().fitter());
  const glm::mat4 clipFromWorld = blended.renderer().lightTransform().clipFromWorld();
  const float inner = 1.0f - 2.0f * 4.0f / 512.0f;  // pcf3's footprint (shadowfit/lookup.glsl) at 512^2
  int changed = 0, changedInside = 0;
  for (std::size_t i = 0; i < a.samples.position.size(); ++i) {
    if (!a.samples.isReceiver(i)) continue;
    ASSERT_EQ(a.samples.layer(i), b.samples.layer(i)) << "the blend does not change which layer serves";
    if (a.samples.shadow[i].x == b.samples.shadow[i].x) continue;
    ++changed;
    const glm::vec4 clip = clipFromWorld * glm::vec4(glm::vec3(b.samples.position[i]), 1.0f);
    const LightCrop& crop = layers[static_cast<std::size_t>(b.samples.layer(i))].crop;
    const glm::vec3 fitted = glm::vec3(clip) / clip.w * crop.scale + crop.bias;
    if (std::max(std::abs(fitted.x), std::abs(fitted.y)) < inner * 0.7f - 0.01f) ++changedInside;
  }
  EXPECT_GT(changed, 50) << "some receivers near layer edges are mixed";
  EXPECT_EQ(changedInside, 0) << "receivers well inside their layer keep its answer";
}

TEST(Partitions, CasterInFrontOfAPartitionsNearPlaneStillShadows) {
  // The cube's shadow on the ground, seen from low down: with tight depth every partition's near
  // plane sits at its own stretch of ground, the cube in front of all of them.
  const Scene scene = [] {
    Scene s = makeBoxOverPlaneScene();
    s.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{0.0f, 0.6f, 3.0f}, {0.0f, 0.0f, 0.0f}, glm::radians(45.0f)}}});
    return s;
  }();
  RenderSettings settings = setSettings(FitTechnique::VisiblePixels, 4, 240, 240);
  settings.fit.depthRange = DepthRange::Tight;
  test::TracedRenderer traced(scene, settings);
  const test::TracedFrame f = traced.frame(0.0);
  int shadowed = 0, shadowedInTest = 0;
  for (std::size_t i = 0; i < f.truth.size(); ++i) {
    if (f.truth[i] != Truth::Shadowed) continue;
    ++shadowed;
    shadowedInTest += f.samples.shadow[i].x < 0.5f ? 1 : 0;
  }
  EXPECT_GT(shadowed, 1000);
  EXPECT_GT(shadowedInTest, shadowed * 97 / 100);
  EXPECT_LT(measureShadows(f.samples, f.truth).mismatch, 0.01);
}

TEST(Cascades, OriginMovesByWholeTexelsWhenTheCameraMovesSlightly) {
  Light sun;
  sun.wsDirection = glm::normalize(glm::vec3(-0.7f, -0.5f, 0.3f));
  const CascadeSettings settings{4, 1024, 0.5f};
  auto cameraAt = [](const glm::vec3& eye) {
    return glm::perspectiveRH_ZO(glm::radians(50.0f), 16.0f / 9.0f, 0.05f, 120.0f) *
           glm::lookAtRH(eye, eye + glm::vec3(0.3f, -0.2f, -1.0f), glm::vec3(0, 1, 0));
  };
  // The scene fit moves too (its bounds follow the animation): the grid must not.
  const LightTransform fitA = fitToSceneBounds(sun, Aabb{glm::vec3(-40, 0, -40), glm::vec3(40, 10, 40)}, 1024);
  const LightTransform fitB = fitToSceneBounds(sun, Aabb{glm::vec3(-41, 0, -39), glm::vec3(40, 11, 42)}, 1024);
  const std::vector<Cascade> a = cascadeCrops(fitA, cameraAt({2.0f, 3.0f, 10.0f}), settings);
  const std::vector<Cascade> b = cascadeCrops(fitB, cameraAt({2.013f, 3.002f, 9.991f}), settings);
  ASSERT_EQ(a.size(), 4u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].texelSize, b[k].texelSize) << "cascade " << k << ": the quantised size must hold";
    for (const auto& [c, fit] : {std::pair{a[k], fitA}, std::pair{b[k], fitB}}) {
      const glm::vec2 texels = c.lsCorner / c.texelSize;
      EXPECT_NEAR(texels.x, std::round(texels.x), 1e-3f) << "cascade " << k;
      EXPECT_NEAR(texels.y, std::round(texels.y), 1e-3f) << "cascade " << k;
      // The crop's lower-left corner, back in the rotation frame, is that corner.
      const glm::vec2 ndcLo = (glm::vec2(-1.0f) - glm::vec2(c.crop.bias)) / glm::vec2(c.crop.scale);
      const glm::vec2 vsLo = (ndcLo - glm::vec2(fit.clipFromLight[3])) / glm::vec2(fit.clipFromLight[0][0], fit.clipFromLight[1][1]);
      const glm::vec2 rsLo = vsLo - glm::vec2(fit.lightFromWorld[3]);
      EXPECT_NEAR(rsLo.x, c.lsCorner.x, 2e-3f * c.texelSize * 1024.0f) << "cascade " << k;
      EXPECT_NEAR(rsLo.y, c.lsCorner.y, 2e-3f * c.texelSize * 1024.0f) << "cascade " << k;
    }
    const glm::vec2 moved = (b[k].lsCorner - a[k].lsCorner) / a[k].texelSize;
    EXPECT_NEAR(moved.x, std::round(moved.x), 1e-3f) << "cascade " << k;
    EXPECT_NEAR(moved.y, std::round(moved.y), 1e-3f) << "cascade " << k;
    if (k > 0) {
      EXPECT_GT(a[k].farDepth, a[k - 1].farDepth);
    }
  }
}

TEST(Partitions, DegenerateViewsStayFinite) {
  struct View {
    const char* name;
    CameraPose camera;
    int partitions;
  };
  const std::vector<View> views = {
      {"sky only", {{0.0f, 2.0f, 0.0f}, {0.0f, 50.0f, 1.0f}, glm::radians(40.0f)}, 4},
      {"everything in one partition: a wall up close", {{-3.75f, 2.0f, -2.0f}, {-3.75f, 2.0f, -6.0f}, glm::radians(20.0f)}, 4},
      {"K = 8 over a thin depth range: the ground from above", {{5.0f, 3.0f, 5.0f}, {5.0f, 0.0f, 5.01f}, glm::radians(10.0f)}, 8},
  };
  for (const View& v : views) {
    Scene scene = makeDefaultScene();
    scene.cameraPath = CameraPath({CameraKey{0.0, v.camera}});
    for (FitTechnique technique : {FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels, FitTechnique::Cascades}) {
      const std::string what = std::string(v.name) + " / " + toString(technique);
      RenderSettings settings = setSettings(technique, v.partitions, 128, 72);
      settings.fit.depthRange = DepthRange::Tight;
      test::TracedRenderer traced(scene, settings);
      const test::TracedFrame f = traced.frame(0.0);
      const std::vector<LightLayer> layers = probe::readLayers(traced.renderer().fitter());
      ASSERT_EQ(layers.size(), static_cast<std::size_t>(v.partitions)) << what;
      int used = 0;
      for (const LightLayer& layer : layers) {
        expectFinite(layer.crop, what);
        EXPECT_TRUE(std::isfinite(layer.farSplit)) << what;
        used += layer.used ? 1 : 0;
      }
      EXPECT_GE(used, 1) << what << ": some layer serves (the scene fit when nothing is kept)";
      for (std::size_t i = 0; i < f.samples.shadow.size(); ++i) {
        ASSERT_TRUE(std::isfinite(f.samples.shadow[i].x)) << what;
        ASSERT_TRUE(std::isfinite(f.samples.shadow[i].y)) << what;
      }
      EXPECT_LT(measureShadows(f.samples, f.truth).mismatch, 0.05) << what;
    }
  }
}

TEST(Partitions, OnTheDefaultSceneShadowedBeatsVisibleBeatsCascadesAtFourLayers) {
  const Scene scene = makeDefaultScene();
  const std::vector<double> times = {2.0, 6.0, 10.0, 14.0, 18.0};
  auto mismatch = [&](FitTechnique technique) {
    RenderSettings settings = setSettings(technique, 4, 480, 270);
    settings.fit.shadowResolution = 1024;
    return test::TracedRenderer(scene, settings).measure(times).mismatch;
  };
  const double csm = mismatch(FitTechnique::Cascades);
  const double sdsm = mismatch(FitTechnique::VisiblePixels);
  const double shadowed = mismatch(FitTechnique::ShadowedPixels);
  EXPECT_LT(sdsm, csm);
  EXPECT_LT(shadowed, sdsm);
}

}  // namespace
}  // namespace shadowfit
