// glTF scenes: files made here in code (tests/gltf/gltf_samples.cpp) load with their skins,
// animations (LINEAR, STEP, CUBICSPLINE) and textures; the skinned pose matches positions computed
// by hand; loaded scenes render, compare against ray-traced truth on the same skinned surface, and
// compose through JSON scene files.
#include "asset/asset_error.hpp"
#include "asset/gltf_document.hpp"
#include "asset/gltf_import.hpp"
#include "asset/scene_file.hpp"
#include "gltf/gltf_builder.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace shadowfit {
namespace {

using test::GltfBuilder;

Scene importBytes(const std::vector<std::uint8_t>& bytes, const std::string& animation = "",
                  GltfImportResult* result = nullptr) {
  const GltfDocument document = loadGltfMemory(bytes.data(), bytes.size(), ".");
  Scene scene;
  GltfImportOptions options;
  options.animation = animation;
  options.imageProblems = &document.imageProblems;
  const GltfImportResult r = importGltf(document.model, options, scene);
  if (result) *result = r;
  scene.finalize();
  return scene;
}

std::vector<glm::vec3> skinnedPositions(const Scene& scene, double t) {
  const Character& c = scene.characters.at(0);
  const std::vector<glm::mat4> skin = c.skinMatrices(t);
  std::vector<glm::vec3> out;
  for (const SkinnedVertex& v : c.mesh.vertices) out.push_back(skinPosition(v, skin));
  return out;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, const std::string& what) {
  EXPECT_NEAR(a.x, b.x, 1e-5f) << what;
  EXPECT_NEAR(a.y, b.y, 1e-5f) << what;
  EXPECT_NEAR(a.z, b.z, 1e-5f) << what;
}

TEST(Gltf, SkinnedStripBendsAsComputedByHand) {
  GltfImportResult result;
  const Scene scene = importBytes(test::skinnedStrip().glb(), "bend", &result);
  ASSERT_EQ(scene.characters.size(), 1u);
  EXPECT_EQ(result.animation, "bend");
  EXPECT_DOUBLE_EQ(result.animationSeconds, 2.0);
  ASSERT_EQ(result.animationNames.size(), 3u);
  const Character& strip = scene.characters[0];
  EXPECT_EQ(strip.jointNames, (std::vector<std::string>{"root", "tip"}));
  ASSERT_EQ(strip.mesh.vertices.size(), 18u);
  EXPECT_EQ(strip.mesh.triangleCount(), 16u);

  // t = 0.5: the tip joint (at y = 1) has turned 45 degrees about z (LINEAR slerp, half way).
  const float a = glm::radians(45.0f), c = std::cos(a), s = std::sin(a);
  const std::vector<glm::vec3> p = skinnedPositions(scene, 0.5);
  for (int column = 0; column < 2; ++column) {
    const float x = column == 0 ? -0.1f : 0.1f;
    // Row 2 (y = 0.5) follows the root, which does not move.
    expectNear(p[2 * 2 + column], {x, 0.5f, 0.0f}, "row y=0.5");
    // Row 8 (y = 2) follows the tip: (0, 1) + R(45) (x, 1).
    expectNear(p[2 * 8 + column], {x * c - 1.0f * s, 1.0f + x * s + 1.0f * c, 0.0f}, "row y=2");
    // Row 4 (y = 1) is half root (x, 1) and half tip (0, 1) + R(45) (x, 0).
    expectNear(p[2 * 4 + column], {0.5f * x + 0.5f * x * c, 1.0f + 0.5f * x * s, 0.0f}, "row y=1");
  }
  // t = 1: 90 degrees; t = 2 (and the loop's t = 0): straight again.
  const std::vector<glm::vec3> q = skinnedPositions(scene, 1.0);
  expectNear(q[2 * 8 + 1], {-1.0f, 1.1f, 0.0f}, "t=1 tip");
  expectNear(skinnedPositions(scene, 2.0)[2 * 8 + 1], {0.1f, 2.0f, 0.0f}, "t=2 loops to rest");
}

TEST(Gltf, StepAndCubicSplineSamplersByHand) {
  const Scene slide = importBytes(test::skinnedStrip().glb(), "1");  // by index
  expectNear(skinnedPositions(slide, 0.5)[0], {-0.1f, 0.0f, 0.0f}, "STEP holds key 0");
  expectNear(skinnedPositions(slide, 1.5)[0], {0.9f, 0.0f, 0.0f}, "STEP jumps to key 1");

  // Hermite at s = 0.5 over dt = 2: 0.125 * 2 * 4 (out-tangent) + 0.5 * 2 + (-0.125) * 2 * 1 = 1.75.
  const Scene cubic = importBytes(test::skinnedStrip().glb(), "cubic");
  expectNear(skinnedPositions(cubic, 1.0)[0], {1.65f, 0.0f, 0.0f}, "CUBICSPLINE mid-way");
  expectNear(skinnedPositions(cubic, 0.0)[0], {-0.1f, 0.0f, 0.0f}, "CUBICSPLINE at key 0");

  const Scene rest = importBytes(test::skinnedStrip().glb(), "none");
  expectNear(skinnedPositions(rest, 1.0)[2 * 8 + 1], {0.1f, 2.0f, 0.0f}, "no animation: bind pose");
}

TEST(Gltf, StripsFansNonIndexedAndMissingNormals) {
  // One quad four ways: a triangle strip and a fan (both non-indexed), an indexed list, and a
  // list without normals (flat normals, so three vertices per triangle).
  GltfBuilder b;
  const int strip = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, "VEC3");  // zig-zag order
  const int fan = b.addFloats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, "VEC3");    // around the corner
  const int normals = b.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int indices = b.addIntegers(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}, "SCALAR");
  b.add("meshes", {{"primitives",
                    {{{"attributes", {{"POSITION", strip}, {"NORMAL", normals}}}, {"mode", 5}},
                     {{"attributes", {{"POSITION", fan}, {"NORMAL", normals}}}, {"mode", 6}},
                     {{"attributes", {{"POSITION", fan}, {"NORMAL", normals}}}, {"indices", indices}},
                     {{"attributes", {{"POSITION", fan}}}, {"indices", indices}}}}});
  b.add("nodes", {{"mesh", 0}});
  const Scene scene = importBytes(b.glb());
  ASSERT_EQ(scene.staticMeshes.size(), 4u);
  for (const StaticMeshSet& set : scene.staticMeshes) {
    ASSERT_EQ(set.mesh.triangleCount(), 2u) << set.name;
    float area = 0.0f;
    for (std::size_t t = 0; t < 6; t += 3) {
      const glm::vec3 a = set.mesh.vertices[set.mesh.indices[t]].position, c = set.mesh.vertices[set.mesh.indices[t + 1]].position,
                      d = set.mesh.vertices[set.mesh.indices[t + 2]].position;
      area += 0.5f * glm::length(glm::cross(c - a, d - a));
    }
    EXPECT_NEAR(area, 1.0f, 1e-6f) << set.name << ": the two triangles tile the unit quad";
  }
  const StaticMesh& flat = scene.staticMeshes[3].mesh;
  EXPECT_EQ(flat.vertices.size(), 6u);
  for (const StaticVertex& v : flat.vertices) EXPECT_NEAR(std::abs(v.normal.z), 1.0f, 1e-6f);
}

TEST(Gltf, SparseAccessorSubstitutesItsValues) {
  // POSITION is a dense accessor of three vertices with vertex 2 replaced by a sparse substitution.
  GltfBuilder b;
  const int dense = b.addFloats({0, 0, 0, 1, 0, 0, 9, 9, 9}, "VEC3");
  const std::vector<std::uint8_t> which = {2};
  const std::vector<float> value = {0, 1, 0};
  const int whichView = b.addView(which.data(), which.size());
  const int valueView = b.addView(value.data(), value.size() * sizeof(float));
  b.json["accessors"][static_cast<std::size_t>(dense)]["sparse"] = {{"count", 1},
                                          {"indices", {{"bufferView", whichView}, {"componentType", 5121}}},
                                          {"values", {{"bufferView", valueView}}}};
  b.add("meshes", {{"primitives", {{{"attributes", {{"POSITION", dense}}}}}}});
  b.add("nodes", {{"mesh", 0}});
  const Scene scene = importBytes(b.glb());
  ASSERT_EQ(scene.staticMeshes.size(), 1u);
  const StaticMesh& mesh = scene.staticMeshes[0].mesh;
  ASSERT_EQ(mesh.vertices.size(), 3u);  // flat normals: one triangle
  EXPECT_EQ(mesh.vertices[2].position, glm::vec3(0.0f, 1.0f, 0.0f));
}

TEST(Gltf, TwoSkinsInOneFileMoveIndependently) {
  // A second rig (nodes 3, 4) 2 m to the side binds a second copy of the strip; "bend" animates
  // only the first rig's tip.
  GltfBuilder b = test::skinnedStrip();
  b.add("nodes", {{"name", "root2"}, {"translation", {2.0, 0.0, 0.0}}, {"children", {4}}});
  b.add("nodes", {{"name", "tip2"}, {"translation", {0.0, 1.0, 0.0}}});
  nlohmann::json skin = b.json["skins"][0];
  skin["joints"] = {3, 4};
  b.add("skins", skin);
  b.add("nodes", {{"name", "strip2"}, {"mesh", 0}, {"skin", 1}});
  b.json["scenes"][0]["nodes"] = {0, 2, 3, 5};
  const Scene scene = importBytes(b.glb(), "bend");
  ASSERT_EQ(scene.characters.size(), 2u);
  const std::vector<glm::vec3> first = skinnedPositions(scene, 1.0);
  const Character& second = scene.characters[1];
  const std::vector<glm::mat4> skin2 = second.skinMatrices(1.0);
  expectNear(first[2 * 8 + 1], {-1.0f, 1.1f, 0.0f}, "first rig bent");
  expectNear(skinPosition(second.mesh.vertices[2 * 8 + 1], skin2), {2.1f, 2.0f, 0.0f}, "second rig at rest, moved");
}

TEST(Gltf, UnknownAnimationNamesTheOnesThereAre) {
  try {
    importBytes(test::skinnedStrip().glb(), "walk");
    FAIL() << "no error";
  } catch (const AssetError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("'walk'"), std::string::npos) << m;
    EXPECT_NE(m.find("'bend'"), std::string::npos) << m;
    EXPECT_NE(m.find("'cubic'"), std::string::npos) << m;
  }
}

TEST(Gltf, GlbDataUriAndExternalBufferLoadTheSame) {
  const GltfBuilder strip = test::skinnedStrip();
  const std::string folder = test::makeTempFolder("gltf-forms");
  strip.writeGlb(folder + "/strip.glb");
  const std::string text = strip.gltfWithDataUri();
  test::writeBytes(folder + "/embedded.gltf", std::vector<std::uint8_t>(text.begin(), text.end()));
  strip.writeGltf(folder + "/external.gltf", "external.bin");
  std::vector<std::vector<glm::vec3>> poses;
  for (const char* name : {"strip.glb", "embedded.gltf", "external.gltf"}) {
    const LoadedSceneFile loaded = loadSceneFile(folder + "/" + name, SceneFileOptions{"bend", false});
    ASSERT_EQ(loaded.scene.characters.size(), 1u) << name;
    poses.push_back(skinnedPositions(loaded.scene, 0.7));
  }
  for (std::size_t v = 0; v < poses[0].size(); ++v) {
    expectNear(poses[1][v], poses[0][v], "data URI");
    expectNear(poses[2][v], poses[0][v], "external .bin");
  }
}

TEST(Gltf, TextureIsDecodedAndAttachedToTheMaterial) {
  const Scene scene = importBytes(test::texturedQuad().glb());
  ASSERT_EQ(scene.staticMeshes.size(), 1u);
  ASSERT_EQ(scene.textures.size(), 1u);
  const TextureImage& image = scene.textures[0];
  EXPECT_EQ(image.width, 2);
  EXPECT_EQ(image.height, 2);
  EXPECT_EQ(image.rgba, (std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255}));
  const int material = scene.staticMeshes[0].material;
  ASSERT_GE(material, 0);
  EXPECT_EQ(scene.materials[static_cast<std::size_t>(material)].baseColorTexture, 0);
  EXPECT_EQ(scene.staticMeshes[0].mesh.vertices[3].texcoord, glm::vec2(0.0f, 0.0f));  // top-left corner
}

TEST(Gltf, TexturedQuadRendersItsFourColours) {
  const std::string folder = test::makeTempFolder("gltf-texture");
  test::texturedQuad().writeGlb(folder + "/quad.glb");
  // Looking straight at the quad, the sun behind the camera: each quadrant shows its texel.
  const test::CommandResult r = test::runShadowfit({"render", "--scene", folder + "/quad.glb", "--ground", "off",
                                                    "--camera", "0,0,2.2:0,0,0", "--light-dir", "0,-0.2,-1",
                                                    "--size", "96x96", "--technique", "basic@256", "--out", folder});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  std::string png;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == ".png") png = entry.path().string();
  ASSERT_FALSE(png.empty());
  const test::RgbImage image = test::readRgb(png);
  ASSERT_GT(image.width, 0);
  const int w = image.width, h = image.height;
  auto at = [&](int x, int y) {
    const unsigned char* p = image.at(x, y);
    return glm::ivec3(p[0], p[1], p[2]);
  };
  // The quadrants' centres are the texel centres (the quad just fills the view).
  const glm::ivec3 tl = at(w / 4, h / 4), tr = at(3 * w / 4, h / 4);
  const glm::ivec3 bl = at(w / 4, 3 * h / 4), br = at(3 * w / 4, 3 * h / 4);
  EXPECT_GT(tl.x, 2 * std::max(tl.y, tl.z) + 20) << "top-left red";
  EXPECT_GT(tr.y, 2 * std::max(tr.x, tr.z) + 20) << "top-right green";
  EXPECT_GT(bl.z, 2 * std::max(bl.x, bl.y) + 20) << "bottom-left blue";
  EXPECT_GT(std::min({br.x, br.y, br.z}), 100) << "bottom-right white";
}

TEST(Gltf, LoadedSkinnedModelRendersAndComparesAgainstTruth) {
  const std::string folder = test::makeTempFolder("gltf-cli");
  test::skinnedStrip().writeGlb(folder + "/strip.glb");
  const test::CommandResult render = test::runShadowfit({"render", "--scene", folder + "/strip.glb", "--frames", "2",
                                                         "--fps", "2", "--size", "160x90",
                                                         "--technique", "fit-shadowed@256", "--out", folder + "/render"});
  ASSERT_EQ(render.exitCode, 0) << render.err;
  EXPECT_TRUE(std::filesystem::exists(folder + "/render/frame_0001.png")) << render.out;
  const test::CommandResult compare = test::runShadowfit({"compare", "--scene", folder + "/strip.glb", "--frames", "2",
                                                          "--size", "160x90", "--techniques", "basic@256,fit-shadowed@256",
                                                          "--out", folder + "/compare"});
  ASSERT_EQ(compare.exitCode, 0) << compare.err;
  std::ifstream in(folder + "/compare/metrics.json");
  const nlohmann::json metrics = nlohmann::json::parse(in);
  ASSERT_EQ(metrics["techniques"].size(), 2u);
  for (const nlohmann::json& t : metrics["techniques"]) EXPECT_GT(t["receivers"].get<double>(), 0.0) << t.dump();
}

TEST(Gltf, TruthTracesTheSameSkinnedSurfaceTheGpuDraws) {
  const std::string folder = test::makeTempFolder("gltf-truth");
  test::skinnedStrip().writeGlb(folder + "/strip.glb");
  const LoadedSceneFile loaded = loadSceneFile(folder + "/strip.glb", SceneFileOptions{"bend", true});
  const Scene& scene = loaded.scene;
  RenderSettings settings;
  settings.width = 200;
  settings.height = 200;
  settings.fit.shadowResolution = 512;
  const double t = 0.6;  // mid-bend
  // A camera close on the bent strip, so most pixels are the skinned mesh.
  const glm::vec3 eye = glm::vec3(0.0f, 1.5f, 2.2f);
  Scene closeUp = scene;
  closeUp.cameraPath = CameraPath({CameraKey{0.0, CameraPose{eye, glm::vec3(0.0f, 1.4f, 0.0f), 0.8f}}});
  test::TracedRenderer close(closeUp, settings);
  const test::TracedFrame frame = close.frame(t);
  RayScene rays(closeUp);
  rays.update(closeUp.evaluate(t));
  int strip = 0, agree = 0;
  for (std::size_t i = 0; i < frame.samples.position.size(); ++i) {
    if (!frame.samples.isGeometry(i)) continue;
    const glm::vec3 p(frame.samples.position[i]);
    if (std::abs(p.z) > 0.05f) continue;  // the strip lies in z = 0 (the ground does not)
    const float distance = glm::length(p - eye);
    ++strip;
    agree += std::abs(rays.firstHit(eye, (p - eye) / distance) - distance) < 1e-3f * distance ? 1 : 0;
  }
  EXPECT_GT(strip, 500);
  EXPECT_GT(agree, strip * 98 / 100) << agree << " of " << strip;
}

TEST(GltfExport, TheWalkerRoundTripsAsASkinnedAnimatedAsset) {
  const std::string folder = test::makeTempFolder("gltf-export");
  const test::CommandResult r = test::runShadowfit({"export", "--scene", "default", "--what", "characters",
                                                    "--out", folder + "/walker.glb"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Scene original = makeDefaultScene();
  const LoadedSceneFile loaded = loadSceneFile(folder + "/walker.glb", SceneFileOptions{"", false});
  ASSERT_EQ(loaded.scene.characters.size(), 1u);
  EXPECT_TRUE(loaded.scene.staticMeshes.empty());
  const Character& a = original.characters[0];
  const Character& b = loaded.scene.characters[0];
  ASSERT_EQ(b.mesh.vertices.size(), a.mesh.vertices.size());
  EXPECT_EQ(b.jointNames, a.jointNames);
  // At key times (30 per second) the pose is the original's; between keys LINEAR is close to it.
  for (double t : {0.0, 1.0 / 3.0, 12.0, 0.51, 7.25}) {
    const std::vector<glm::mat4> sa = a.skinMatrices(t), sb = b.skinMatrices(t);
    const bool key = std::abs(t * 30.0 - std::round(t * 30.0)) < 1e-9;
    float worst = 0.0f;
    for (std::size_t v = 0; v < a.mesh.vertices.size(); ++v)
      worst = std::max(worst, glm::length(skinPosition(a.mesh.vertices[v], sa) - skinPosition(b.mesh.vertices[v], sb)));
    EXPECT_LT(worst, key ? 1e-4f : 2e-2f) << "t " << t;
  }
}

TEST(GltfExport, TheWholeDefaultSceneRoundTripsWithItsInstances) {
  const std::string folder = test::makeTempFolder("gltf-export-all");
  const test::CommandResult r = test::runShadowfit({"export", "--scene", "default", "--out", folder + "/default.glb"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const Scene original = makeDefaultScene();
  const LoadedSceneFile loaded = loadSceneFile(folder + "/default.glb", SceneFileOptions{"", false});
  EXPECT_EQ(loaded.scene.triangleCount(), original.triangleCount());
  ASSERT_EQ(loaded.scene.staticMeshes.size(), original.staticMeshes.size());
  for (std::size_t i = 0; i < original.staticMeshes.size(); ++i) {
    const Aabb a = original.staticMeshes[i].bounds(), b = loaded.scene.staticMeshes[i].bounds();
    expectNear(b.min, a.min, original.staticMeshes[i].name + " min");
    expectNear(b.max, a.max, original.staticMeshes[i].name + " max");
  }
}

// Many entries naming one file: loaded (the file read once, its notes said once); over the
// documented limit of entries: refused up front.
TEST(SceneFile, ManyEntriesOfOneModelLoadAndTooManyAreRefused) {
  const std::string folder = test::makeTempFolder("scene-many");
  test::texturedQuad().writeGlb(folder + "/quad.glb");
  auto sceneOf = [&](std::size_t count) {
    nlohmann::json models = nlohmann::json::array();
    for (std::size_t i = 0; i < count; ++i) models.push_back({{"file", "quad.glb"}, {"translation", {2.0 * static_cast<double>(i), 0, 0}}});
    const std::string path = folder + "/scene" + std::to_string(count) + ".json";
    std::ofstream(path) << nlohmann::json{{"models", models}, {"ground", false}}.dump();
    return path;
  };
  const LoadedSceneFile loaded = loadSceneFile(sceneOf(kMaxSceneModels));
  // One copy of the mesh and its texture, drawn at every entry's placement.
  const LoadedSceneFile one = loadSceneFile(sceneOf(1));
  ASSERT_EQ(loaded.scene.staticMeshes.size(), 1u);
  EXPECT_EQ(loaded.scene.materials.size(), one.scene.materials.size());
  const std::vector<glm::mat4>& instances = loaded.scene.staticMeshes[0].worldFromModel;
  ASSERT_EQ(instances.size(), kMaxSceneModels);
  for (std::size_t i : {std::size_t(1), std::size_t(57), kMaxSceneModels - 1})
    EXPECT_NEAR(glm::distance(glm::vec3(instances[i][3]), glm::vec3(instances[0][3]) + glm::vec3(2.0f * static_cast<float>(i), 0, 0)), 0.0f, 1e-3f) << i;
  for (std::size_t i = 0; i < loaded.notes.size(); ++i)
    for (std::size_t j = i + 1; j < loaded.notes.size(); ++j) EXPECT_NE(loaded.notes[i], loaded.notes[j]);
  try {
    loadSceneFile(sceneOf(kMaxSceneModels + 1));
    ADD_FAILURE() << "accepted more models than the limit";
  } catch (const AssetError& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit of " + std::to_string(kMaxSceneModels)), std::string::npos) << e.what();
  }
}

// A list that names one large model more times than the triangle limit allows is refused at the
// entry that passes it, before the rest are loaded; a model named with two animations is loaded twice.
TEST(SceneFile, TheTriangleLimitIsCheckedEntryByEntry) {
  const std::string folder = test::makeTempFolder("scene-triangles");
  test::grid(200'000).writeGlb(folder + "/grid.glb");
  SceneFileOptions noGround;
  noGround.ground = false;
  const std::size_t gridTriangles = loadSceneFile(folder + "/grid.glb", noGround).scene.triangleCount();
  ASSERT_GE(gridTriangles, 200'000u);
  const std::size_t fit = kMaxSceneTriangles / gridTriangles;
  nlohmann::json models = nlohmann::json::array();
  for (std::size_t i = 0; i < fit + 5; ++i) models.push_back({{"file", "grid.glb"}, {"translation", {30.0 * static_cast<double>(i), 0, 0}}});
  std::ofstream(folder + "/over.json") << nlohmann::json{{"models", models}, {"ground", false}}.dump();
  try {
    loadSceneFile(folder + "/over.json");
    ADD_FAILURE() << "accepted " << (fit + 5) * gridTriangles << " triangles";
  } catch (const AssetError& e) {
    EXPECT_NE(std::string(e.what()).find("grid.glb: the models add up to " + std::to_string((fit + 1) * gridTriangles) +
                                         " triangles, over the limit of " + std::to_string(kMaxSceneTriangles)),
              std::string::npos)
        << e.what();
  }
  models.erase(models.begin() + static_cast<std::ptrdiff_t>(fit), models.end());
  std::ofstream(folder + "/fits.json") << nlohmann::json{{"models", models}, {"ground", false}}.dump();
  const LoadedSceneFile fits = loadSceneFile(folder + "/fits.json");
  EXPECT_EQ(fits.scene.triangleCount(), fit * gridTriangles);
  EXPECT_EQ(fits.scene.staticMeshes.size(), 1u);
}

// A scene a million units from the origin renders and traces as the same scene at the origin:
// scene files are re-based on their centre in double before anything becomes a float.
TEST(SceneFile, AFarSceneMeasuresAsTheSameSceneAtTheOrigin) {
  const std::string folder = test::makeTempFolder("scene-far");
  ASSERT_EQ(test::runShadowfit({"export", "--scene", "default", "--out", folder + "/default.glb"}).exitCode, 0);
  std::ofstream(folder + "/near.json") << R"({"models": [{"file": "default.glb"}]})";
  std::ofstream(folder + "/far.json") << R"({"models": [{"file": "default.glb", "translation": [1000000, 0, -500000]}]})";
  const LoadedSceneFile far = loadSceneFile(folder + "/far.json");
  EXPECT_EQ(far.scene.worldOrigin, glm::dvec3(1000000.0, 0.0, -500000.0));
  EXPECT_LT(glm::length(far.scene.staticBounds().center()), 100.0f);
  for (const char* light : {"sun", "spot"}) {
    auto measure = [&](const std::string& scene) {
      const std::string out = folder + "/" + scene + "-" + light;
      const test::CommandResult r = test::runShadowfit({"compare", "--scene", folder + "/" + scene + ".json", "--light", light,
                                                        "--size", "192x108", "--time", "6", "--techniques",
                                                        "basic@1024,fit-shadowed@1024", "--out", out});
      EXPECT_EQ(r.exitCode, 0) << r.err;
      std::ifstream in(out + "/metrics.json");
      return nlohmann::json::parse(in);
    };
    const nlohmann::json a = measure("near"), b = measure("far");
    for (std::size_t k = 0; k < 2; ++k) {
      const nlohmann::json& x = a["techniques"][k];
      const nlohmann::json& y = b["techniques"][k];
      EXPECT_GT(x.at("receivers").get<long>(), 1000) << light;
      EXPECT_NEAR(y.at("receivers").get<double>(), x.at("receivers").get<double>(), 0.01 * x.at("receivers").get<double>()) << light;
      EXPECT_NEAR(y.at("mismatch").get<double>(), x.at("mismatch").get<double>(), 0.05 * x.at("mismatch").get<double>() + 1e-5)
          << light << " " << x.at("name");
    }
  }
}

// A scene scaled by 0.01 or 100 measures as at scale 1 (the close-up at t = 10 s, where the camera's
// near plane used to clip a scene 0.01 the size: 10.2% mismatch against 2.7%): the camera's near
// plane and the truth's ray offset are relative to the scene's size, the bias and keep tolerances to
// the fitted texel. Free crops (+nosnap): snap's texel ladder is anchored at 1 world unit,
// so its grid's phase, and with it the figure, differs from scale to scale (docs/reference/scene-files.md, "Scale").
TEST(SceneFile, AScaledSceneMeasuresAsAtScaleOne) {
  const std::string folder = test::makeTempFolder("scene-scaled");
  ASSERT_EQ(test::runShadowfit({"export", "--scene", "default", "--out", folder + "/default.glb"}).exitCode, 0);
  auto measure = [&](const std::string& scale) {
    std::ofstream(folder + "/s" + scale + ".json") << R"({"models": [{"file": "default.glb", "scale": )" << scale << "}]}";
    const std::string out = folder + "/out" + scale;
    const test::CommandResult r =
        test::runShadowfit({"compare", "--scene", folder + "/s" + scale + ".json", "--size", "192x108", "--time", "10",
                            "--techniques", "basic@512+nosnap,fit-visible@512+nosnap", "--out", out});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out + "/metrics.json");
    return nlohmann::json::parse(in);
  };
  const nlohmann::json one = measure("1");
  for (const char* scale : {"0.01", "100"}) {
    const nlohmann::json scaled = measure(scale);
    for (std::size_t k = 0; k < 2; ++k) {
      const nlohmann::json& x = one["techniques"][k];
      const nlohmann::json& y = scaled["techniques"][k];
      EXPECT_GT(x.at("mismatch").get<double>(), 0.005) << "the close-up has shadow edges to miss";
      EXPECT_NEAR(y.at("receivers").get<double>(), x.at("receivers").get<double>(), 0.01 * x.at("receivers").get<double>())
          << scale;
      EXPECT_NEAR(y.at("mismatch").get<double>(), x.at("mismatch").get<double>(), 0.1 * x.at("mismatch").get<double>())
          << scale << " " << x.at("name");
    }
  }
}

// --camera, like --light-pos, is read in the scene's own coordinates, whatever re-basing did: the
// same view of a scene a million units out measures as it does at the origin.
TEST(SceneFile, AFixedCameraIsReadInTheScenesCoordinates) {
  const std::string folder = test::makeTempFolder("scene-far-camera");
  ASSERT_EQ(test::runShadowfit({"export", "--scene", "default", "--out", folder + "/default.glb"}).exitCode, 0);
  std::ofstream(folder + "/near.json") << R"({"models": [{"file": "default.glb"}]})";
  std::ofstream(folder + "/far.json") << R"({"models": [{"file": "default.glb", "translation": [999990, 0, 0]}]})";
  auto measure = [&](const std::string& scene, const std::string& camera) {
    const std::string out = folder + "/" + scene;
    const test::CommandResult r = test::runShadowfit({"compare", "--scene", folder + "/" + scene + ".json", "--camera", camera,
                                                      "--size", "160x90", "--techniques", "basic@1024", "--out", out});
    EXPECT_EQ(r.exitCode, 0) << r.err;
    std::ifstream in(out + "/metrics.json");
    return nlohmann::json::parse(in)["techniques"][0];
  };
  const nlohmann::json near = measure("near", "6,4,9:0,1,0"), far = measure("far", "999996,4,9:999990,1,0");
  EXPECT_GT(near.at("receivers").get<long>(), 5000);
  EXPECT_NEAR(far.at("receivers").get<double>(), near.at("receivers").get<double>(), 0.01 * near.at("receivers").get<double>());
}

// A model whose own node sits a million units out is re-based too.
TEST(SceneFile, GeometryFarInsideAModelIsRebased) {
  const std::string folder = test::makeTempFolder("model-far");
  GltfBuilder quad = test::texturedQuad();
  quad.json["nodes"][0]["translation"] = {2000000.0, 10.0, 0.0};
  quad.writeGlb(folder + "/far.glb");
  const LoadedSceneFile loaded = loadSceneFile(folder + "/far.glb");
  EXPECT_EQ(loaded.scene.worldOrigin.x, 2000000.0);
  EXPECT_LT(glm::length(loaded.scene.staticBounds().center()), 100.0f);
}

// A file of characters only, far out: re-based from its joints (there are no static bounds).
TEST(SceneFile, CharactersFarInsideAModelAreRebased) {
  const std::string folder = test::makeTempFolder("characters-far");
  GltfBuilder strip = test::skinnedStrip();
  for (nlohmann::json& node : strip.json["nodes"])
    if (node.value("name", "") == "root") node["translation"] = {0.0, 0.0, -3000000.0};
  strip.writeGlb(folder + "/far.glb");
  const LoadedSceneFile loaded = loadSceneFile(folder + "/far.glb", SceneFileOptions{"bend", false});
  ASSERT_EQ(loaded.scene.characters.size(), 1u);
  EXPECT_EQ(loaded.scene.worldOrigin.z, -3000000.0);
  EXPECT_LT(glm::length(loaded.scene.evaluate(0.5).wsBounds.center()), 10.0f);
}

TEST(SceneFile, ComposesModelsWithTransformsLightsAndCamera) {
  const std::string folder = test::makeTempFolder("scene-file");
  test::skinnedStrip().writeGlb(folder + "/strip.glb");
  test::texturedQuad().writeGlb(folder + "/quad.glb");
  std::ofstream(folder + "/scene.json") << R"({
    "models": [
      {"file": "strip.glb", "translation": [2, 0, 0], "animation": "slide"},
      {"file": "quad.glb", "scale": 0.5, "rotationDegrees": [0, 90, 0]}
    ],
    "ground": false,
    "sun": {"direction": [0, -1, -1], "intensity": 3},
    "point": {"position": [1, 2.5, -1], "intensity": 4},
    "camera": [{"time": 0, "eye": [0, 2, 6], "target": [0, 1, 0]}, {"time": 4, "eye": [6, 2, 0], "target": [0, 1, 0]}]
  })";
  const LoadedSceneFile loaded = loadSceneFile(folder + "/scene.json");
  const Scene& scene = loaded.scene;
  ASSERT_EQ(scene.characters.size(), 1u);
  ASSERT_EQ(scene.staticMeshes.size(), 1u);  // the quad; no ground
  EXPECT_EQ(scene.triangleCount(), 18u);
  expectNear(skinnedPositions(scene, 1.5)[0], {2.9f, 0.0f, 0.0f}, "placed strip, STEP key 1");
  // The quad turned 90 degrees about y and halved: its corner (1, 1, 0) lands at (0, 0.5, -0.5).
  const glm::mat4& quad = scene.staticMeshes[0].worldFromModel.at(0);
  expectNear(glm::vec3(quad * glm::vec4(1.0f, 1.0f, 0.0f, 1.0f)), {0.0f, 0.5f, -0.5f}, "quad corner");
  expectNear(scene.sun.wsDirection, glm::normalize(glm::vec3(0.0f, -1.0f, -1.0f)), "sun");
  EXPECT_FLOAT_EQ(scene.sun.intensity, 3.0f);
  expectNear(scene.point.wsPosition, {1.0f, 2.5f, -1.0f}, "point");
  EXPECT_EQ(scene.point.type, LightType::Point);
  EXPECT_FLOAT_EQ(scene.point.intensity, 4.0f);
  ASSERT_EQ(scene.cameraPath.keys().size(), 2u);
  expectNear(scene.cameraPath.evaluate(0.0).wsEye, {0.0f, 2.0f, 6.0f}, "camera key 0");
  expectNear(scene.cameraPath.keys()[1].pose.wsEye, {6.0f, 2.0f, 0.0f}, "camera key 1");
}

TEST(SceneFile, ErrorsNameTheFileAndTheField) {
  const std::string folder = test::makeTempFolder("scene-file-bad");
  test::skinnedStrip().writeGlb(folder + "/strip.glb");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"models": [{"file": "strip.glb", "scale": -1}]})", "models[0].scale must be a number"},
      {R"({"models": [{"file": "strip.glb", "translation": [1e7, 0, 0]}]})",
       "models[0].translation must be an array of 3 numbers within +-1e+06"},
      {R"({"modles": []})", "modles is not a known field"},
      {R"({"models": []})", "models must be a non-empty array"},
      {R"({"models": [{"file": "strip.glb"}], "sun": {"direction": [0, 0, 0]}})", "sun.direction must not be zero"},
      {R"({"models": [{"file": "strip.glb"}], "camera": [{"time": 1, "eye": [0,1,2], "target": [0,0,0]}]})",
       "camera[0].time must be 0"},
      {R"({"models": [{"file": "strip.glb", "animation": "run"}]})", "strip.glb: no animation 'run'"},
      {R"({"models": [{"file": "gone.glb"}]})", "gone.glb: cannot open"},
      {R"({"models": [)", "line 1 column 13: not valid JSON: syntax error"},
      {R"({"models": [{"file": "."}]})", "models[0].file names a folder"},
      {R"([1, 2])", "the scene file's top level must be a JSON object, not array"},
      {R"({"models": [5]})", "models[0] must be a JSON object, not number"},
      {R"({"models": [{"file": "strip.glb"}], "sun": "bright"})", "sun must be a JSON object, not string"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = folder + "/scene" + std::to_string(i) + ".json";
    std::ofstream(path) << cases[i].first;
    const test::CommandResult r = test::runShadowfit({"info", "--scene", path});
    EXPECT_EQ(r.exitCode, 1) << cases[i].first;
    EXPECT_NE(r.err.find(cases[i].second), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// A model's animation by index, as docs/reference/scene-files.md allows: a number or its digits; a bad one is named.
TEST(SceneFile, AModelsAnimationIsChosenByNameOrIndex) {
  const std::string folder = test::makeTempFolder("scene-file-animation");
  test::skinnedStrip().writeGlb(folder + "/strip.glb");
  const std::vector<std::pair<std::string, std::string>> good = {{"1", "slide"}, {"\"1\"", "slide"}, {"\"cubic\"", "cubic"}};
  for (const auto& [animation, name] : good) {
    std::ofstream(folder + "/scene.json") << R"({"models": [{"file": "strip.glb", "animation": )" << animation << "}]}";
    const test::CommandResult r =
        test::runShadowfit({"info", "--scene", folder + "/scene.json"}, {"env", "SHADOWFIT_LOG=info"});
    EXPECT_EQ(r.exitCode, 0) << animation << ": " << r.err;
    EXPECT_NE(r.err.find("animation '" + name + "'"), std::string::npos) << animation << ": " << r.err;
  }
  std::ofstream(folder + "/scene.json") << R"({"models": [{"file": "strip.glb", "animation": 99}]})";
  const test::CommandResult past = test::runShadowfit({"info", "--scene", folder + "/scene.json"});
  EXPECT_EQ(past.exitCode, 1);
  EXPECT_NE(past.err.find("no animation '99'; the file has 3 animations: 'bend' (index 0), 'slide' (index 1), 'cubic' (index 2)"),
            std::string::npos)
      << past.err;
  std::ofstream(folder + "/scene.json") << R"({"models": [{"file": "strip.glb", "animation": -1}]})";
  const test::CommandResult r = test::runShadowfit({"info", "--scene", folder + "/scene.json"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find("models[0].animation must be a name, \"none\" or an index"), std::string::npos) << r.err;
}

TEST(SceneFile, InfoDescribesALoadedScene) {
  const std::string folder = test::makeTempFolder("scene-info");
  test::skinnedStrip().writeGlb(folder + "/strip.glb");
  const test::CommandResult r = test::runShadowfit({"info", "--scene", folder + "/strip.glb"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("characters:       1 (2 joints)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("triangles:        528"), std::string::npos) << r.out;  // 16 + the 16x16-tile ground
  EXPECT_NE(r.out.find("load time:"), std::string::npos) << r.out;
}

TEST(SceneFile, UnsupportedFeaturesAreReportedOnce) {
  GltfBuilder b = test::skinnedStrip();
  b.json["cameras"] = {{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}};
  b.json["meshes"][0]["primitives"][0]["targets"] = {{{"POSITION", 0}}};
  b.add("meshes", b.json["meshes"][0]);
  b.add("nodes", {{"mesh", 1}, {"skin", 0}});
  b.json["scenes"][0]["nodes"].push_back(3);
  const std::string folder = test::makeTempFolder("gltf-notes");
  b.writeGlb(folder + "/notes.glb");
  const test::CommandResult r = test::runShadowfit({"info", "--scene", folder + "/notes.glb"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto count = [&](const std::string& phrase) {
    std::size_t n = 0;
    for (std::size_t at = r.err.find(phrase); at != std::string::npos; at = r.err.find(phrase, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("morph targets were ignored"), 1u) << r.err;  // two primitives have them
  EXPECT_EQ(count("cameras were ignored"), 1u) << r.err;
  EXPECT_NE(r.err.find(folder + "/notes.glb: "), std::string::npos) << r.err;
}

}  // namespace
}  // namespace shadowfit
