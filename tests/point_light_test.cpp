// Point lights: six cube faces of K layers of one set (face k looks along +x, -x, +y, -y, +z, -z;
// its layers are k * K .. k * K + K - 1), the thesis' fit applied per face and K partitions within
// each. Which face serves which receiver, the per-face reduction against a CPU one, the partitions
// within a face, a caster across a seam, and placements that could go wrong.
#include "reference/shadow_metrics.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/shapes.hpp"
#include "test_support.hpp"

#include <shadowfit/light_fit.hpp>
#include <shadowfit/light_fitter_probe.hpp>
#include <shadowfit/names.hpp>
#include <shadowfit/partitions.hpp>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <fstream>

namespace shadowfit {
namespace {

RenderSettings pointSettings(FitTechnique technique, int width = 320, int height = 180, int perFace = 1) {
  RenderSettings s = test::smallFrame(technique, width, height, 512);
  s.fit.light = LightType::Point;  // the renderer makes it six faces of `perFace` layers
  s.fit.partitions = perFace;
  return s;
}

// How far `d` is from the nearest seam between faces: the gap between its two largest
// components, relative to its length (0 on a seam).
float seamDistance(const glm::vec3& d) {
  glm::vec3 a = glm::abs(d);
  if (a.x < a.y) std::swap(a.x, a.y);
  if (a.y < a.z) std::swap(a.y, a.z);
  if (a.x < a.y) std::swap(a.x, a.y);
  return (a.x - a.y) / std::max(glm::length(d), 1e-6f);
}

TEST(PointLight, EveryReceiverIsServedByTheOneFaceThatHoldsIt) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  for (const auto& [technique, perFace] : {std::pair{FitTechnique::SceneBounds, 1}, std::pair{FitTechnique::VisiblePixels, 1},
                                           std::pair{FitTechnique::ShadowedPixels, 1}, std::pair{FitTechnique::ShadowedPixels, 2}}) {
    test::TracedRenderer traced(scene, pointSettings(technique, 320, 180, perFace));
    ASSERT_EQ(traced.renderer().fitter().layerCount(), 6 * perFace);
    const test::TracedFrame f = traced.frame(3.0);
    std::array<int, 6> served{};
    int receivers = 0, wrongFace = 0, unserved = 0;
    for (std::size_t i = 0; i < f.samples.position.size(); ++i) {
      if (!f.samples.isReceiver(i)) continue;
      ++receivers;
      const glm::vec3 d = glm::vec3(f.samples.position[i]) - scene.point.wsPosition;
      if (technique == FitTechnique::ShadowedPixels && f.samples.shadow[i].z == 0.0f) {
        // Left out of every face's fit because S' calls it clearly lit: it must read lit.
        ++unserved;
        ASSERT_EQ(f.samples.shadow[i].x, 1.0f) << "receiver " << i;
        continue;
      }
      ASSERT_EQ(f.samples.shadow[i].z, 1.0f) << "receiver " << i << " served by no face";
      const int layer = static_cast<int>(f.samples.shadow[i].w);
      ASSERT_GE(layer, 0);
      ASSERT_LT(layer, 6 * perFace);
      ++served[static_cast<std::size_t>(layer / perFace)];
      if (layer / perFace != cubeFaceOf(d) && seamDistance(d) > 1e-4f) ++wrongFace;
    }
    EXPECT_GT(receivers, 20000) << toString(technique);
    EXPECT_EQ(wrongFace, 0) << toString(technique);
    if (technique == FitTechnique::ShadowedPixels) {
      EXPECT_GT(unserved, 0) << "S' leaves the clearly lit out";
    }
    int faces = 0;
    for (int n : served) faces += n > 0 ? 1 : 0;
    EXPECT_GE(faces, 5) << toString(technique) << ": the lamp among the columns lights the view through most faces";
  }
}

// fit-visible's boxes, one per face in that face's coordinates, against the same reduction done on
// the CPU from the metrics pass's positions of the visible pixels (which the GPU reconstructs from
// depth: equal to within float precision, and a pixel on a seam may fall to either face, so boxes
// within two texels and counts within a few pixels).
TEST(PointLight, PerFaceBoundsEqualACpuReductionOfTheSamples) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  test::TracedRenderer traced(scene, pointSettings(FitTechnique::VisiblePixels));
  const test::TracedFrame f = traced.frame(5.0);
  const LightTransform& fit = traced.renderer().lightTransform();
  ASSERT_TRUE(fit.cubeFaces);
  std::array<glm::vec3, 6> lo, hi;
  lo.fill(glm::vec3(1e30f));
  hi.fill(glm::vec3(-1e30f));
  std::array<int, 6> count{};
  for (std::size_t i = 0; i < f.samples.position.size(); ++i) {
    if (!f.samples.isGeometry(i)) continue;
    const glm::vec3 d = glm::vec3(fit.lightFromWorld * glm::vec4(glm::vec3(f.samples.position[i]), 1.0f));
    const int face = cubeFaceOf(d);
    const glm::vec4 clip = fit.clipFromLight * glm::vec4(cubeFaceView(d, face), 1.0f);
    if (clip.w <= 0.0f) continue;
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    const auto k = static_cast<std::size_t>(face);
    lo[k] = glm::min(lo[k], ndc);
    hi[k] = glm::max(hi[k], ndc);
    ++count[k];
  }
  const float texel = 2.0f * 2.0f / 512.0f;  // two texels of NDC
  int compared = 0;
  for (int k = 0; k < 6; ++k) {
    const LightBounds gpu = probe::readBounds(traced.renderer().fitter(), k);
    const auto i = static_cast<std::size_t>(k);
    EXPECT_NEAR(static_cast<double>(gpu.count), count[i], 0.002 * count[i] + 8.0) << "face " << k;
    if (count[i] < 100) continue;
    ++compared;
    for (int c = 0; c < 2; ++c) {
      EXPECT_NEAR(gpu.min[c], lo[i][c], texel) << "face " << k << " axis " << c;
      EXPECT_NEAR(gpu.max[c], hi[i][c], texel) << "face " << k << " axis " << c;
      EXPECT_LT(hi[i][c] - lo[i][c], 1.99f) << "face " << k << ": the box is smaller than the face";
    }
    EXPECT_NEAR(gpu.min.z, lo[i].z, 1e-3f) << "face " << k;
    EXPECT_NEAR(gpu.max.z, hi[i].z, 1e-3f) << "face " << k;
  }
  EXPECT_GE(compared, 4);
  // The crops bound the boxes: every face with pixels is fitted, and tighter than the whole face.
  for (const LightLayer& layer : probe::readLayers(traced.renderer().fitter()))
    if (layer.used && layer.bounds.count > 0) {
      EXPECT_GE(std::min(layer.crop.scale.x, layer.crop.scale.y), 1.0f);
    }
}

// Two layers a face: each face's kept pixels (the first dispatch's box and view-depth range of
// that face alone) split between its own two layers, by the log split of the face's range (depth
// partitions) or into two tiles of the face's box; the layers' boxes lie inside the face's box.
// And the partitions spend their texels where they are needed: 2x256 a face measures below 256 a
// face against Embree (on this frame 1.29% against 3.40% at 320x180; `compare --light point
// --size 640x360 --frames 4`: fit-shadowed@2x512 0.44% against fit-shadowed@512 0.71%).
TEST(PointLight, PartitionsWithinAFaceSplitThatFacesKeptPixels) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  for (const PartitionLayout layout : {PartitionLayout::Depth, PartitionLayout::LightTiles}) {
    RenderSettings settings = pointSettings(FitTechnique::VisiblePixels, 320, 180, 2);
    settings.fit.research.layout = layout;
    test::TracedRenderer traced(scene, settings);
    traced.frame(5.0);
    const LightFitter& fitter = traced.renderer().fitter();
    const std::vector<LightLayer> layers = probe::readLayers(fitter);
    ASSERT_EQ(layers.size(), 12u);
    int facesSplit = 0;
    for (int face = 0; face < 6; ++face) {
      const LightBounds kept = probe::readKeptBounds(fitter, face);
      const LightBounds range = probe::readDepthRange(fitter, face);
      const std::string what = std::string(toString(layout)) + " face " + std::to_string(face);
      std::uint32_t split = 0;
      for (int i = 0; i < 2; ++i) {
        const int k = 2 * face + i;
        const LightBounds box = layout == PartitionLayout::Depth ? probe::readBounds(fitter, k) : probe::readTileBounds(fitter, k);
        split += box.count;
        if (box.count == 0) continue;
        for (int c = 0; c < 3; ++c) {
          EXPECT_GE(box.min[c], kept.min[c]) << what;
          EXPECT_LE(box.max[c], kept.max[c]) << what;
        }
        if (layout == PartitionLayout::Depth) {
          const float far = logPartitionSplit(range.min.x, range.max.x, i, 2);
          EXPECT_NEAR(layers[static_cast<std::size_t>(k)].farSplit, far, 1e-4f * far) << what;
        }
      }
      EXPECT_EQ(split, kept.count) << what;
      if (kept.count > 1000) ++facesSplit;
    }
    EXPECT_GE(facesSplit, 4) << toString(layout) << ": the lamp among the columns lights the view through most faces";
  }
  std::array<double, 2> mismatch{};
  for (int perFace = 1; perFace <= 2; ++perFace) {
    RenderSettings settings = pointSettings(FitTechnique::ShadowedPixels, 320, 180, perFace);
    settings.fit.shadowResolution = 256;
    test::TracedRenderer traced(scene, settings);
    mismatch[static_cast<std::size_t>(perFace - 1)] = traced.measure({5.0}).mismatch;
  }
  EXPECT_LT(mismatch[1], 0.8 * mismatch[0]) << "2x256 a face " << mismatch[1] << " against 256 a face " << mismatch[0];
}

// A 20 m ground, a lamp 3 m up at the origin and a flat box at 45 degrees below it toward +x: the
// box straddles the seam between the -y face (down) and the +x face, and so does its shadow on
// the ground (around x = 3, where |x| = |y - 3|). Both halves must match the ray-traced truth.
TEST(PointLight, ACasterAcrossASeamShadowsBothSides) {
  test::glContext();
  Scene scene;
  scene.name = "seam";
  StaticMeshSet ground{"ground", {}, {glm::mat4(1.0f)}};
  shapes::addTiledGround(ground.mesh, {-10.0f, -10.0f}, {10.0f, 10.0f}, 4, 4, glm::vec3(0.7f), glm::vec3(0.6f));
  StaticMeshSet box{"box", {}, {glm::mat4(1.0f)}};
  shapes::addBox(box.mesh, glm::translate(glm::mat4(1.0f), {1.5f, 1.5f, 0.0f}), {0.8f, 0.1f, 0.6f}, glm::vec3(0.8f));
  scene.staticMeshes.push_back(std::move(ground));
  scene.staticMeshes.push_back(std::move(box));
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{3.0f, 6.0f, 5.0f}, {3.0f, 0.0f, 0.0f}, glm::radians(45.0f)}}});
  scene.point.type = LightType::Point;
  scene.point.wsPosition = {0.0f, 3.0f, 0.0f};
  scene.finalize();
  for (const auto& [technique, filter] : {std::pair{FitTechnique::SceneBounds, "point"}, std::pair{FitTechnique::VisiblePixels, "point"},
                                          std::pair{FitTechnique::ShadowedPixels, "point"}, std::pair{FitTechnique::SceneBounds, "pcf5"},
                                          std::pair{FitTechnique::VisiblePixels, "gauss9"}}) {
    RenderSettings settings = pointSettings(technique, 320, 240);
    settings.fit.filter = *ShadowFilter::parse(filter);  // a wide footprint next to the seam reads only its own face
    test::TracedRenderer traced(scene, settings);
    const test::TracedFrame f = traced.frame(0.0);
    const std::vector<ShadowError> errors = classifyErrors(f.samples, f.truth);
    std::array<int, 6> shadowed{}, nearShadow{}, wrong{};
    double seamLit = 0.0, seamLitFactor = 0.0;  // lit ground on the seam (x = 3, |z| < 3), beside the box's shadow
    for (std::size_t i = 0; i < errors.size(); ++i) {
      if (!f.samples.isReceiver(i)) continue;
      const glm::vec3 p(f.samples.position[i]);
      const glm::vec3 d = p - scene.point.wsPosition;
      const int face = cubeFaceOf(d);
      ASSERT_NE(face, 2) << "nothing visible lies above the lamp";
      const int layer = static_cast<int>(f.samples.shadow[i].w);
      // fit-shadowed leaves out what S' calls clearly lit (no layer, read lit).
      ASSERT_TRUE(layer == face || (layer == -1 && technique == FitTechnique::ShadowedPixels) || seamDistance(d) < 1e-4f)
          << layer << " " << face;
      const auto k = static_cast<std::size_t>(face);
      if (f.truth[i] == Truth::Shadowed && p.y < 0.01f) ++shadowed[k];
      if (f.truth[i] == Truth::Lit && p.y < 0.01f && std::abs(p.x - 3.0f) < 0.3f && std::abs(p.z) > 1.6f &&
          std::abs(p.z) < 2.6f) {
        seamLit += 1.0;
        seamLitFactor += f.samples.shadow[i].x;
      }
      if (std::abs(p.x - 3.0f) < 1.6f && std::abs(p.z) < 1.0f && p.y < 0.01f) {  // around the shadow on the ground
        ++nearShadow[k];
        wrong[k] += errors[i] != ShadowError::None ? 1 : 0;
      }
    }
    const std::string what = std::string(toString(technique)) + "/" + filter;
    // Lit ground on the seam reads fully lit under every filter: no darkening where the faces meet.
    ASSERT_GT(seamLit, 100.0) << what;
    EXPECT_GT(seamLitFactor / seamLit, 0.999) << what;
    for (const int face : {0, 3}) {  // +x and -y
      const auto k = static_cast<std::size_t>(face);
      EXPECT_GT(shadowed[k], 200) << what << " face " << face << " holds its half of the shadow";
      ASSERT_GT(nearShadow[k], 500) << what << " face " << face;
      EXPECT_LT(static_cast<double>(wrong[k]) / nearShadow[k], 0.03) << what << " face " << face;
    }
  }
}

// The faces reach past 90 degrees by kCubeSeamTexels: a point on a seam lies that many texels
// inside both faces it borders, so a filter's footprint there never leaves the face it reads.
TEST(PointLight, FacesReachPastTheSeamsByTheFootprintMargin) {
  Light lamp;
  lamp.type = LightType::Point;
  lamp.wsPosition = {1.0f, 2.0f, 3.0f};
  for (const int resolution : {64, 512, 4096}) {
    const LightTransform fit = fitToSceneBounds(lamp, Aabb{{-10.0f, 0.0f, -10.0f}, {10.0f, 5.0f, 10.0f}}, resolution);
    ASSERT_TRUE(fit.cubeFaces && fit.perspective);
    const float inner = 1.0f - 2.0f * kCubeSeamTexels / static_cast<float>(resolution);
    for (const glm::vec3& d : {glm::vec3(1.0f, -1.0f, 0.3f), glm::vec3(-2.0f, 0.5f, 2.0f), glm::vec3(0.2f, 1.0f, -1.0f)}) {
      int bordering = 0;
      for (int face = 0; face < 6; ++face) {
        const glm::vec4 clip = fit.clipFromLight * glm::vec4(cubeFaceView(d, face), 1.0f);
        if (clip.w <= 0.0f) continue;
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        if (std::max(std::abs(ndc.x), std::abs(ndc.y)) > 1.0f) continue;
        ++bordering;
        EXPECT_NEAR(std::max(std::abs(ndc.x), std::abs(ndc.y)), inner, 1e-4f) << "resolution " << resolution << " face " << face;
      }
      EXPECT_EQ(bordering, 2) << "a seam point lies in the two faces it borders";
    }
    // Every direction is in its own face, inside the margin.
    for (const glm::vec3& d : {glm::vec3(0.3f, -1.0f, 0.2f), glm::vec3(-1.0f, 0.9f, 0.1f), glm::vec3(0.0f, 0.0f, -1.0f)}) {
      const glm::vec4 clip = fit.clipFromLight * glm::vec4(cubeFaceView(d, cubeFaceOf(d)), 1.0f);
      EXPECT_LE(std::max(std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)), inner + 1e-5f);
      EXPECT_GT(clip.w, 0.0f);
    }
  }
}

// A lamp far from the scene sees it in a corner of one face: that face is cropped to the scene's
// projection (every corner of the box inside it, the crop a power-of-two share of the face), the
// faces the box straddles or misses keep the whole face, the crop holds still while the box moves
// a little, and a lamp inside the box crops nothing.
TEST(PointLight, AFarLampsFaceIsCroppedToTheScene) {
  const Aabb box{{-20.0f, 0.0f, -20.0f}, {20.0f, 5.0f, 20.0f}};
  Light lamp;
  lamp.type = LightType::Point;
  lamp.wsPosition = {400.0f, 10.0f, 0.0f};
  const LightTransform fit = fitToSceneBounds(lamp, box, 1024);
  for (int face = 0; face < 6; ++face) {
    const glm::vec4 crop = fit.faceCrops[static_cast<std::size_t>(face)];
    if (face != 1) {  // -x looks at the scene; the others see none of it or straddle it
      EXPECT_EQ(crop, glm::vec4(1.0f, 1.0f, 0.0f, 0.0f)) << "face " << face;
      continue;
    }
    EXPECT_GE(std::min(crop.x, crop.y), 4.0f) << "the scene is a few degrees of a 90-degree face";
    EXPECT_EQ(std::exp2(std::round(std::log2(crop.x))), crop.x);
    for (const glm::vec3& corner : box.corners()) {
      const glm::vec4 clip = fit.clipFromLight * glm::vec4(cubeFaceView(corner - lamp.wsPosition, face), 1.0f);
      const glm::vec2 cropped = glm::vec2(clip) / clip.w * glm::vec2(crop) + glm::vec2(crop.z, crop.w);
      EXPECT_LE(std::max(std::abs(cropped.x), std::abs(cropped.y)), 1.0f);
    }
  }
  Aabb moved = box;
  moved.max.y += 0.05f;  // a character raising an arm
  EXPECT_EQ(fitToSceneBounds(lamp, moved, 1024).faceCrops, fit.faceCrops);
  lamp.wsPosition = {1.0f, 2.0f, 3.0f};
  EXPECT_EQ(fitToSceneBounds(lamp, box, 1024).faceCrops, identityFaceCrops());
}

// Lamps 10 m to 1000 m from the default scene keep their shadows. With whole 90-degree faces S'
// (128^2 a face here) had texels of 6 m at 400 m, its keep tolerance (two texels) called every
// receiver lit, and fit-shadowed served none: 5.4% and 5.3% mismatch, all of it false-lit, at 400
// and 1000 m (now 1.8% and 2.6%, mostly false shadow on ground the lamp grazes at under 1.5 degrees).
TEST(PointLight, ADistantLampKeepsItsShadows) {
  const std::string out = test::makeTempFolder("point-far");
  for (const char* position : {"10,10,0", "100,10,0", "400,10,0", "1000,10,0"}) {
    const test::CommandResult r =
        test::runShadowfit({"compare", "--light", "point", "--light-pos", position, "--size", "192x108", "--time", "4",
                            "--techniques", "basic@512,fit-shadowed@512", "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out + "/metrics.json");
    const nlohmann::json m = nlohmann::json::parse(in);
    for (const nlohmann::json& t : m.at("techniques")) {
      EXPECT_GT(t.at("served").get<double>(), 0.5) << position << " " << t.at("name");
      EXPECT_LT(t.at("false_lit").get<double>(), 0.02) << position << " " << t.at("name") << ": shadows lost";
    }
  }
}

// Placements that could divide by zero or leave a face empty: the lamp inside a column, at the
// camera, under the ground (nothing it lights is visible). Everything stays finite and serves.
TEST(PointLight, DegeneratePlacementsStayFinite) {
  test::glContext();
  const CameraPose camera{{4.0f, 2.0f, 6.0f}, {0.0f, 1.0f, 0.0f}, glm::radians(50.0f)};
  const std::vector<std::pair<const char*, glm::vec3>> placements = {
      {"inside a column", {-1.25f, 2.5f, -6.0f}}, {"at the camera", camera.wsEye}, {"under the ground", {0.0f, -3.0f, 0.0f}}};
  for (const auto& [name, position] : placements) {
    Scene scene = makeDefaultScene();
    scene.cameraPath = CameraPath({CameraKey{0.0, camera}});
    scene.point.wsPosition = position;
    for (const FitTechnique technique : {FitTechnique::SceneBounds, FitTechnique::VisiblePixels, FitTechnique::ShadowedPixels}) {
      const std::string what = std::string(name) + " / " + toString(technique);
      RenderSettings settings = pointSettings(technique, 128, 72);
      settings.fit.depthRange = DepthRange::Tight;
      test::TracedRenderer traced(scene, settings);
      const test::TracedFrame f = traced.frame(0.0);
      const LightTransform& fit = traced.renderer().lightTransform();
      EXPECT_TRUE(std::isfinite(fit.nearPlane) && std::isfinite(fit.farPlane) && fit.nearPlane > 0.0f) << what;
      for (const LightLayer& layer : probe::readLayers(traced.renderer().fitter()))
        for (int c = 0; c < 3; ++c)
          EXPECT_TRUE(std::isfinite(layer.crop.scale[c]) && std::isfinite(layer.crop.bias[c])) << what;
      for (const glm::vec4& s : f.samples.shadow) {
        ASSERT_TRUE(std::isfinite(s.x)) << what;
        ASSERT_TRUE(std::isfinite(s.y)) << what;
      }
      const ShadowMetrics m = measureShadows(f.samples, f.truth);
      EXPECT_TRUE(std::isfinite(m.mismatch)) << what;
    }
  }
}

// The command line: compare measures the six faces against truth (KxRES: K layers a face); what a
// point light does not serve is a usage error naming why.
TEST(PointLight, CompareMeasuresTheFacesAndRefusesWhatItDoesNotServe) {
  const std::string out = test::makeTempFolder("point-compare");
  const test::CommandResult r =
      test::runShadowfit({"compare", "--light", "point", "--size", "192x108", "--time", "3", "--techniques",
                          "basic@256,fit-visible@2x256,fit-shadowed@256,basic@1024", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::ifstream in(out + "/metrics.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("light"), "point");
  ASSERT_EQ(j.at("techniques").size(), 4u);
  for (const nlohmann::json& t : j["techniques"]) {
    const int perFace = t.at("name") == "fit-visible@2x256" ? 2 : 1;
    EXPECT_EQ(t.at("partitions"), perFace) << t.at("name");
    EXPECT_EQ(t.at("layers"), 6 * perFace) << t.at("name");
    if (t.at("technique") != "fit-shadowed") {
      EXPECT_EQ(t.at("served").get<double>(), 1.0) << t.at("name");
    }
    EXPECT_GT(t.at("receivers").get<long>(), 5000) << t.at("name");
  }
  EXPECT_LT(j["techniques"][3].at("mismatch").get<double>(), j["techniques"][0].at("mismatch").get<double>());
  EXPECT_LT(j["techniques"][2].at("mismatch").get<double>(), j["techniques"][0].at("mismatch").get<double>());
  for (const auto& [techniques, expected] :
       {std::pair{"fit-shadowed@6x512", "takes 1..4 partitions per cube face, got 6"}, std::pair{"basic@2x512", "one layer per cube face"},
        std::pair{"fit-counted@512", "serves basic, fit-visible and fit-shadowed"},
        std::pair{"csm@4x512", "serves basic, fit-visible and fit-shadowed"}}) {
    const test::CommandResult bad = test::runShadowfit({"compare", "--light", "point", "--techniques", techniques, "--out", out});
    EXPECT_EQ(bad.exitCode, 2) << techniques;
    EXPECT_NE(bad.err.find(expected), std::string::npos) << bad.err;
  }
  const test::CommandResult badPosition = test::runShadowfit({"render", "--light", "point", "--light-pos", "1,nan,2", "--out", out});
  EXPECT_EQ(badPosition.exitCode, 2);
  EXPECT_NE(badPosition.err.find("--light-pos"), std::string::npos) << badPosition.err;
  const test::CommandResult ignored =
      test::runShadowfit({"render", "--light", "sun", "--light-pos", "1,2,3", "--size", "64x36", "--out", out + "/r"});
  EXPECT_EQ(ignored.exitCode, 0) << ignored.err;
  EXPECT_NE(ignored.err.find("--light-pos sets the point light"), std::string::npos) << ignored.err;
}

}  // namespace
}  // namespace shadowfit
