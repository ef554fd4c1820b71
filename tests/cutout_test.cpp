// Cut-out casters (Material::cutsOut): in the truth (reference/cutout_mask.hpp) Embree's shadow
// rays pass through a quad where its base-colour alpha is below the cutoff, texel for texel; on
// the GPU every pass discards the cut-out (shaders/common/alpha_cutout.glsl), so the shadow map
// holds the same checkerboard.
#include "asset/gltf_document.hpp"
#include "asset/gltf_export.hpp"
#include "asset/gltf_import.hpp"
#include "reference/cutout_region.hpp"
#include "reference/ray_scene.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/shapes.hpp"
#include "test_support.hpp"

#include <shadowfit/names.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace shadowfit {
namespace {

constexpr int kChecker = 8;  // texels per side of the quad's alpha checkerboard

// A 10 m ground and, 1 m above it, a 2 m quad over x, z in [-1, 1] (u = (x + 1) / 2, v = (z + 1) / 2)
// whose material is `material` with an 8 x 8 checkerboard of alpha 255 and 0 (square (0, 0)
// opaque; `squares` x `squares` of them), each square `texelsPerSquare` texels wide.
Scene quadOverGround(const Material& material, int texelsPerSquare = 1, int squares = kChecker) {
  Scene scene;
  StaticMeshSet ground{"ground", {}, {glm::mat4(1.0f)}};
  shapes::addTiledGround(ground.mesh, {-5.0f, -5.0f}, {5.0f, 5.0f}, 1, 1, glm::vec3(0.7f), glm::vec3(0.7f));
  StaticMeshSet quad{"cut-out", {}, {glm::mat4(1.0f)}, 0};
  for (const glm::vec2 c : {glm::vec2(-1.0f, -1.0f), glm::vec2(1.0f, -1.0f), glm::vec2(1.0f, 1.0f), glm::vec2(-1.0f, 1.0f)})
    quad.mesh.vertices.push_back(StaticVertex{{c.x, 1.0f, c.y}, {0.0f, 1.0f, 0.0f}, glm::vec3(0.5f), (c + 1.0f) * 0.5f});
  quad.mesh.indices = {0, 2, 1, 0, 3, 2};
  const int side = squares * texelsPerSquare;
  TextureImage checker{"checker", side, side, {}};
  for (int row = 0; row < side; ++row)
    for (int column = 0; column < side; ++column) {
      const std::uint8_t alpha = (row / texelsPerSquare + column / texelsPerSquare) % 2 == 0 ? 255 : 0;
      checker.rgba.insert(checker.rgba.end(), {200, 200, 200, alpha});
    }
  scene.textures.push_back(checker);
  scene.materials.push_back(material);
  scene.materials.back().baseColorTexture = 0;
  scene.staticMeshes.push_back(std::move(ground));
  scene.staticMeshes.push_back(std::move(quad));
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{0.0f, 6.0f, 4.0f}, {0.0f, 0.0f, 0.0f}, glm::radians(50.0f)}}});
  scene.sun.wsDirection = {0.0f, -1.0f, 0.0f};
  scene.finalize();
  return scene;
}

// Ground receivers at n x n points of every texel's footprint under the quad (away from the
// texel's edges by a tenth of it), row-major over (row, column) of the texture.
PixelSamples groundUnderTheQuad(int perTexel) {
  PixelSamples s;
  s.width = kChecker * perTexel;
  s.height = kChecker * perTexel;
  for (int j = 0; j < s.height; ++j)
    for (int i = 0; i < s.width; ++i) {
      const float u = (static_cast<float>(i % perTexel) + 0.5f) / static_cast<float>(perTexel) * 0.8f + 0.1f;
      const float v = (static_cast<float>(j % perTexel) + 0.5f) / static_cast<float>(perTexel) * 0.8f + 0.1f;
      const float x = -1.0f + 2.0f * (static_cast<float>(i / perTexel) + u) / kChecker;
      const float z = -1.0f + 2.0f * (static_cast<float>(j / perTexel) + v) / kChecker;
      s.position.emplace_back(x, 0.0f, z, 1.0f);
      s.normal.emplace_back(0.0f, 1.0f, 0.0f, 1.0f);
      s.shadow.emplace_back(1.0f, 0.0f, 0.0f, -1.0f);
    }
  return s;
}

// Whether texel (row, column)'s footprint should be shadowed: the texel is opaque.
bool opaqueTexel(std::size_t pixel, int perTexel) {
  const int width = kChecker * perTexel;
  const int i = static_cast<int>(pixel) % width, j = static_cast<int>(pixel) / width;
  return (j / perTexel + i / perTexel) % 2 == 0;
}

TEST(Cutouts, TheTruthsShadowOfACheckerboardMaskIsTheCheckerboardTexelForTexel) {
  const int perTexel = 3;
  const PixelSamples ground = groundUnderTheQuad(perTexel);
  Material mask;
  mask.alphaMode = AlphaMode::Mask;
  const Scene scene = quadOverGround(mask);
  const RayScene rays(scene);
  const std::vector<Truth> truth = rays.traceShadows(ground, scene.sun);
  int wrong = 0, shadowed = 0;
  for (std::size_t p = 0; p < truth.size(); ++p) {
    const Truth expected = opaqueTexel(p, perTexel) ? Truth::Shadowed : Truth::Lit;
    wrong += truth[p] != expected ? 1 : 0;
    shadowed += truth[p] == Truth::Shadowed ? 1 : 0;
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(shadowed, static_cast<int>(truth.size()) / 2);

  // Drawn opaque (the error the truth used to hide), the whole quad shadows.
  const Scene opaque = quadOverGround(Material{});
  const std::vector<Truth> solid = RayScene(opaque).traceShadows(ground, opaque.sun);
  EXPECT_EQ(std::count(solid.begin(), solid.end(), Truth::Shadowed), static_cast<long>(solid.size()));
}

// The factor's alpha multiplies the texture's; BLEND cuts below one half whatever the cutoff says.
TEST(Cutouts, TheFactorScalesAlphaAndBlendCutsBelowOneHalf) {
  const PixelSamples ground = groundUnderTheQuad(1);
  auto shadowedCount = [&](const Material& m) {
    const Scene scene = quadOverGround(m);
    const std::vector<Truth> t = RayScene(scene).traceShadows(ground, scene.sun);
    return std::count(t.begin(), t.end(), Truth::Shadowed);
  };
  const long half = kChecker * kChecker / 2;
  Material m;
  m.alphaMode = AlphaMode::Mask;
  m.alphaCutoff = 0.7f;
  m.baseColorFactor.a = 0.6f;  // 0.6 x 255/255 < 0.7: nothing casts
  EXPECT_EQ(shadowedCount(m), 0);
  m.alphaCutoff = 0.5f;  // 0.6 >= 0.5: the opaque texels cast
  EXPECT_EQ(shadowedCount(m), half);
  m.alphaMode = AlphaMode::Blend;
  m.alphaCutoff = 0.9f;  // ignored by BLEND
  EXPECT_EQ(shadowedCount(m), half);
  m.baseColorFactor.a = 0.4f;
  EXPECT_EQ(shadowedCount(m), 0);
}

// The shadow maps honour the cut-out too: seen from beside and below the quad, the ground's
// shadow factor under each texel's centre (away from its edges by a fifth of a texel, more than
// the filter's footprint) is the truth's, in every technique and for the point and the spot (0
// wrong of 1534 and 2114 samples); with the light passes drawing the quad opaque (--opaque-casters,
// what the passes did before alpha was honoured) every sample under a hole is wrong (767 of 1534).
TEST(Cutouts, EveryTechniquesShadowOfTheCheckerboardIsTheTruthsAwayFromTexelEdges) {
  Material mask;
  mask.alphaMode = AlphaMode::Mask;
  Scene scene = quadOverGround(mask);
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{0.0f, 0.7f, 3.5f}, {0.0f, 0.2f, 0.0f}, glm::radians(60.0f)}}});
  const Scene box = makeBoxOverPlaneScene();  // its spot and point light, 6 m over the origin
  scene.spot = box.spot;
  scene.point = box.point;
  scene.finalize();
  struct Case {
    LightType light;
    FitTechnique technique;
    bool opaqueCasters = false;  // the light passes draw the quad opaque (RenderSettings::opaqueCasters)
  };
  for (const Case c : {Case{LightType::Sun, FitTechnique::SceneBounds}, Case{LightType::Sun, FitTechnique::ShadowedPixels},
                       Case{LightType::Sun, FitTechnique::Cascades}, Case{LightType::Spot, FitTechnique::ShadowedPixels},
                       Case{LightType::Point, FitTechnique::ShadowedPixels}, Case{LightType::Sun, FitTechnique::SceneBounds, true}}) {
    RenderSettings s = test::smallFrame(c.technique, 480, 270, 1024);
    s.fit.light = c.light;
    s.opaqueCasters = c.opaqueCasters;
    if (c.technique == FitTechnique::Cascades) s.fit.partitions = 2;
    test::TracedRenderer traced(scene, s);
    const test::TracedFrame f = traced.frame(0.0);
    const glm::vec3 light = c.light == LightType::Sun ? glm::vec3(0.0f) : scene.spot.wsPosition;
    int checked = 0, shadowed = 0, wrong = 0;
    for (std::size_t i = 0; i < f.samples.position.size(); ++i) {
      if (!f.samples.isReceiver(i) || std::abs(f.samples.position[i].y) > 1e-3f) continue;
      // Where the light's ray from the ground point crosses the quad's plane (y = 1), in texels.
      const glm::vec3 p(f.samples.position[i]);
      const glm::vec3 toLight = c.light == LightType::Sun ? glm::vec3(0.0f, 1.0f, 0.0f) : glm::normalize(light - p);
      const glm::vec3 q = p + toLight * (1.0f / toLight.y);
      const glm::vec2 texel = (glm::vec2(q.x, q.z) + 1.0f) * 0.5f * static_cast<float>(kChecker);
      const glm::vec2 within = texel - glm::floor(texel);
      if (glm::any(glm::lessThan(texel, glm::vec2(0.0f))) || glm::any(glm::greaterThanEqual(texel, glm::vec2(kChecker))) ||
          glm::any(glm::lessThan(within, glm::vec2(0.2f))) || glm::any(glm::greaterThan(within, glm::vec2(0.8f))))
        continue;
      ++checked;
      const bool truthShadowed = f.truth[i] == Truth::Shadowed;
      shadowed += truthShadowed ? 1 : 0;
      wrong += (f.samples.shadow[i].x < 0.5f) != truthShadowed ? 1 : 0;
    }
    const std::string what = std::string(toString(c.light)) + " " + toString(c.technique) + (c.opaqueCasters ? " opaque" : "");
    EXPECT_GT(checked, 1000) << what;
    EXPECT_NEAR(static_cast<double>(shadowed) / checked, 0.5, 0.15) << what << ": the checkerboard's shadow";
    if (c.opaqueCasters) {
      EXPECT_EQ(wrong, checked - shadowed) << what << ": every sample under a hole reads shadowed";
    } else {
      EXPECT_LE(wrong, checked / 200) << what << ": " << wrong << " of " << checked;
    }
  }
}

// The instrument reads the cut-out as the technique does (shadowfit/alpha_cutout.glsl: level 0,
// bilinear): a quad of a 512^2 one-texel checkerboard at alphaCutoff 1, which the light's 256^2
// map and the camera minify about tenfold. The passes used to read a mip level (alpha 0.5
// everywhere: all cut out) where the truth read level 0's nearest texel (half the texels kept):
// every receiver under a kept texel was wrong, about half of those under the quad. Read alike, the
// bilinear alpha reaches 1 nowhere between texel centres, and both see light through all of it.
TEST(Cutouts, TheGpuAndTheTruthReadAMinifiedCutOutAlike) {
  Material mask;
  mask.alphaMode = AlphaMode::Mask;
  mask.alphaCutoff = 1.0f;
  Scene scene = quadOverGround(mask, 1, 512);
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{0.0f, 1.5f, 5.0f}, {0.0f, 0.0f, 0.0f}, glm::radians(40.0f)}}});
  scene.finalize();
  test::TracedRenderer traced(scene, test::smallFrame(FitTechnique::SceneBounds, 320, 180, 256));
  const test::TracedFrame f = traced.frame(0.0);
  int under = 0, wrong = 0;
  for (std::size_t i = 0; i < f.samples.position.size(); ++i) {
    const glm::vec4 p = f.samples.position[i];
    if (!f.samples.isReceiver(i) || std::abs(p.y) > 1e-3f || std::abs(p.x) > 0.95f || std::abs(p.z) > 0.95f) continue;
    ++under;
    wrong += (f.samples.shadow[i].x < 0.5f) != (f.truth[i] == Truth::Shadowed) ? 1 : 0;
  }
  EXPECT_GT(under, 1000);
  EXPECT_LE(wrong, under / 100) << wrong << " of " << under;
}

// The default scene's lattice screen (BuiltinSceneOptions::cutout, --cutout): the truth throws its
// holes onto the plaza (about (12/16)^2 of its shadow is lit through them), where drawn opaque it
// would shadow all of it; without the option the scene has no cut-out.
TEST(Cutouts, TheDefaultScenesLatticeScreenThrowsItsHoles) {
  const Scene plain = makeDefaultScene();
  EXPECT_TRUE(std::none_of(plain.materials.begin(), plain.materials.end(), [](const Material& m) { return m.cutsOut(); }));
  BuiltinSceneOptions options;
  options.cutout = true;
  Scene scene = makeDefaultScene(options);
  ASSERT_FALSE(scene.materials.empty());
  ASSERT_EQ(scene.materials.back().alphaMode, AlphaMode::Mask);
  // Ground points whose ray toward the sun crosses the screen's plane (x = 4) inside it.
  const glm::vec3 toSun = -scene.sun.wsDirection;
  PixelSamples ground;
  for (float x = 0.8f; x < 3.3f; x += 0.05f)
    for (float hitZ = 1.2f; hitZ < 3.8f; hitZ += 0.05f) {
      const float t = (4.0f - x) / toSun.x;
      const float hitY = t * toSun.y;
      if (hitY < 0.5f || hitY > 2.1f) continue;
      ground.position.emplace_back(x, 0.0f, hitZ - t * toSun.z, 1.0f);
      ground.normal.emplace_back(0.0f, 1.0f, 0.0f, 1.0f);
      ground.shadow.emplace_back(1.0f, 0.0f, 0.0f, -1.0f);
    }
  ground.width = static_cast<int>(ground.position.size());
  ground.height = 1;
  auto litShare = [&](const Scene& s) {
    const std::vector<Truth> truth = RayScene(s).traceShadows(ground, s.sun);
    return static_cast<double>(std::count(truth.begin(), truth.end(), Truth::Lit)) / static_cast<double>(truth.size());
  };
  ASSERT_GT(ground.position.size(), 500u);
  const double lit = litShare(scene);
  EXPECT_GT(lit, 0.3) << "the holes let the sun through";
  EXPECT_LT(lit, 0.8) << "the bars cast";
  scene.materials.back().alphaMode = AlphaMode::Opaque;
  EXPECT_LT(litShare(scene), 0.05) << "drawn opaque, the screen shadows all of its footprint";
}

// alphaMode, alphaCutoff and the factor's alpha survive an export and an import (the glTF file's
// MASK quad then casts the same checkerboard); an unknown alphaMode is refused by name.
TEST(Cutouts, AlphaModeCutoffAndFactorRoundTripThroughAGltfFile) {
  Material m;
  m.alphaMode = AlphaMode::Mask;
  m.alphaCutoff = 0.3f;
  m.baseColorFactor.a = 0.8f;
  const Scene original = quadOverGround(m);
  const std::string path = test::makeTempFolder("cutout-gltf") + "/quad.glb";
  exportGltf(original, path);
  const GltfDocument document = loadGltfFile(path);
  Scene loaded;
  GltfImportOptions options;
  options.imageProblems = &document.imageProblems;
  importGltf(document.model, options, loaded);
  ASSERT_EQ(loaded.materials.size(), 1u);
  EXPECT_EQ(loaded.materials[0].alphaMode, AlphaMode::Mask);
  EXPECT_FLOAT_EQ(loaded.materials[0].alphaCutoff, 0.3f);
  EXPECT_FLOAT_EQ(loaded.materials[0].baseColorFactor.a, 0.8f);
  EXPECT_TRUE(loaded.materials[0].doubleSided);  // the built-in material's, written and read back
  ASSERT_GE(loaded.materials[0].baseColorTexture, 0);
  loaded.sun.wsDirection = {0.0f, -1.0f, 0.0f};
  loaded.finalize();
  const PixelSamples ground = groundUnderTheQuad(1);
  const std::vector<Truth> truth = RayScene(loaded).traceShadows(ground, loaded.sun);
  for (std::size_t p = 0; p < truth.size(); ++p)
    EXPECT_EQ(truth[p], opaqueTexel(p, 1) ? Truth::Shadowed : Truth::Lit) << "texel " << p;

  tinygltf::Model bad = document.model;
  bad.materials[0].alphaMode = "CUTOUT";
  Scene refused;
  try {
    importGltf(bad, options, refused);
    ADD_FAILURE() << "an unknown alphaMode was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("alphaMode 'CUTOUT' is not OPAQUE, MASK or BLEND"), std::string::npos) << e.what();
  }
}

// compare --cutout-region's receivers: under the quad (which its opaque self shadows, and nothing
// else) every ground point stays, holes included, whatever the truth there; beside it none does;
// a scene without a cut-out has no region.
TEST(Cutouts, TheShadowRegionIsWhereTheCutOutAloneShadows) {
  Material mask;
  mask.alphaMode = AlphaMode::Mask;
  const Scene scene = quadOverGround(mask);
  const CutoutShadowRegion region(scene);
  ASSERT_TRUE(region.any());
  PixelSamples s = groundUnderTheQuad(2);
  const std::size_t under = s.position.size();
  for (int i = 0; i < 64; ++i) {  // a row of ground beside the quad
    s.position.emplace_back(2.0f + 0.02f * static_cast<float>(i), 0.0f, 0.0f, 1.0f);
    s.normal.emplace_back(0.0f, 1.0f, 0.0f, 1.0f);
    s.shadow.emplace_back(1.0f, 0.0f, 0.0f, -1.0f);
  }
  s.height = 1;
  s.width = static_cast<int>(s.position.size());
  const std::vector<Truth> truth = RayScene(scene).traceShadows(s, scene.sun);
  const std::vector<Truth> inside = region.restrict(s, scene.sun, truth);
  int lit = 0;
  for (std::size_t i = 0; i < inside.size(); ++i) {
    EXPECT_EQ(inside[i] != Truth::NotReceiver, i < under) << i;
    if (i < under) {
      EXPECT_EQ(inside[i], truth[i]) << i;
    }
    lit += i < under && inside[i] == Truth::Lit ? 1 : 0;
  }
  EXPECT_EQ(lit, static_cast<int>(under) / 2) << "the holes, lit in the truth, are in the region";
  Material opaque;
  EXPECT_FALSE(CutoutShadowRegion(quadOverGround(opaque)).any());
}

// glTF doubleSided: a single-sided quad seen from its back is culled by the camera passes (the
// camera sees the ground through it, in its shadow: the light passes draw both sides), seen from
// its front it is drawn; a double-sided one is drawn from both sides. The quad faces up (its
// triangles wind counter-clockwise seen from above); the camera looks down on it, or, with the
// winding flipped, at its back.
TEST(Cutouts, SingleSidedSurfacesAreCulledFromBehindByTheCameraAndStillCast) {
  for (const bool doubleSided : {false, true})
    for (const bool flipped : {false, true}) {
      Material material;
      material.doubleSided = doubleSided;
      Scene scene = quadOverGround(material);
      std::vector<std::uint32_t>& indices = scene.staticMeshes[1].mesh.indices;
      indices = flipped ? std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3} : std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2};
      scene.textures.clear();
      scene.materials[0].baseColorTexture = -1;  // opaque
      scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{0.0f, 4.0f, 0.5f}, {0.0f, 0.0f, 0.0f}, glm::radians(40.0f)}}});
      scene.finalize();
      test::TracedRenderer traced(scene, test::smallFrame(FitTechnique::SceneBounds, 160, 90, 512));
      const test::TracedFrame f = traced.frame(0.0);
      int onQuad = 0, groundUnderIt = 0, groundUnderItLit = 0;
      for (std::size_t i = 0; i < f.samples.position.size(); ++i) {
        if (!f.samples.isGeometry(i)) continue;
        const glm::vec3 p(f.samples.position[i]);
        if (std::abs(p.x) > 0.9f || std::abs(p.z) > 0.9f) continue;
        if (std::abs(p.y - 1.0f) < 1e-3f) ++onQuad;
        if (std::abs(p.y) < 1e-3f) {
          ++groundUnderIt;
          groundUnderItLit += f.samples.shadow[i].x >= 0.5f || f.truth[i] == Truth::Lit ? 1 : 0;
        }
      }
      const bool culled = !doubleSided && flipped;
      const std::string what = std::string(doubleSided ? "double" : "single") + "-sided, " + (flipped ? "back" : "front");
      EXPECT_EQ(onQuad > 1000, !culled) << what << ": " << onQuad << " quad pixels";
      EXPECT_EQ(groundUnderIt > 1000, culled) << what << ": " << groundUnderIt << " ground pixels under it";
      EXPECT_EQ(groundUnderItLit, 0) << what << ": the quad still shadows the ground in the map and the truth";
    }
}

}  // namespace
}  // namespace shadowfit
