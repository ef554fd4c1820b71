// The scene's many lights (Scene::lights): the default scene's lamps (--lights N), a scene JSON's
// "lights" list and a glTF file's KHR_lights_punctual lights, their values and their refusals.
#include "asset/asset_error.hpp"
#include "asset/scene_file.hpp"
#include "gltf/gltf_builder.hpp"
#include "scene/builtin_scenes.hpp"
#include "scene/scene_lights.hpp"
#include "test_support.hpp"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

namespace shadowfit {
namespace {

std::string loadError(const std::string& path) {
  try {
    loadSceneFile(path);
  } catch (const AssetError& e) {
    return e.what();
  }
  return "";
}

// Deterministic and valid: lamp k is the same whatever the count, points and spots mixed, every
// one with a range, on the plaza and clear of the colonnade's columns.
TEST(SceneLights, TheDefaultScenesLampsAreFixedValidAndClearOfTheColumns) {
  const std::vector<Light> all = defaultSceneLamps(kMaxDefaultSceneLamps);
  ASSERT_EQ(all.size(), static_cast<std::size_t>(kMaxDefaultSceneLamps));
  const std::vector<Light> some = defaultSceneLamps(10);
  for (std::size_t k = 0; k < some.size(); ++k) {
    EXPECT_EQ(some[k].wsPosition, all[k].wsPosition) << k;
    EXPECT_EQ(some[k].type, all[k].type) << k;
  }
  int spots = 0;
  for (const Light& lamp : all) {
    EXPECT_EQ(sceneLightProblem(lamp), "");
    EXPECT_GT(lamp.range, 0.0f);
    spots += lamp.type == LightType::Spot;
    EXPECT_LE(std::max(std::abs(lamp.wsPosition.x), std::abs(lamp.wsPosition.z)), 17.5f);
    for (int i = 0; i < 8; ++i)  // the columns stand at x = -8.75 + 2.5 i, z = -6
      EXPECT_GT(glm::distance(glm::vec2(lamp.wsPosition.x, lamp.wsPosition.z), glm::vec2(-8.75f + 2.5f * static_cast<float>(i), -6.0f)), 1.5f);
  }
  EXPECT_GT(spots, 10);
  EXPECT_LT(spots, 32);
  EXPECT_TRUE(defaultSceneLamps(0).empty());
  BuiltinSceneOptions options;
  options.lamps = 16;
  EXPECT_EQ(makeDefaultScene(options).lights.size(), 16u);
  EXPECT_TRUE(makeDefaultScene().lights.empty());
}

// A scene JSON's "lights": positions and targets in the file's coordinates, moved with the scene's
// re-basing; the cone in degrees; absent range unbounded.
TEST(SceneLights, AListedLightLoadsInTheScenesCoordinates) {
  const std::string folder = test::makeTempFolder("scene-lights");
  test::texturedQuad().writeGlb(folder + "/quad.glb");
  std::ofstream(folder + "/lit.json") << R"({"models": [{"file": "quad.glb", "translation": [999990, 0, 0]}], "lights": [
    {"type": "point", "position": [999992, 3, 0], "range": 7, "intensity": 2, "color": [1, 0.5, 0.25]},
    {"type": "spot", "position": [999990, 4, 0], "target": [999990, 0, 0], "innerAngleDegrees": 20, "outerAngleDegrees": 30},
    {"type": "directional", "direction": [0, -2, 0]}]})";
  const LoadedSceneFile loaded = loadSceneFile(folder + "/lit.json");
  const Scene& scene = loaded.scene;
  EXPECT_EQ(scene.worldOrigin, glm::dvec3(999990.0, 0.0, 0.0));
  ASSERT_EQ(scene.lights.size(), 3u);
  EXPECT_EQ(scene.lights[0].type, LightType::Point);
  EXPECT_EQ(scene.lights[0].wsPosition, glm::vec3(2.0f, 3.0f, 0.0f));
  EXPECT_EQ(scene.lights[0].range, 7.0f);
  EXPECT_EQ(scene.lights[0].color, glm::vec3(1.0f, 0.5f, 0.25f));
  EXPECT_EQ(scene.lights[1].type, LightType::Spot);
  EXPECT_NEAR(glm::distance(scene.lights[1].wsDirection, glm::vec3(0.0f, -1.0f, 0.0f)), 0.0f, 1e-6f);
  EXPECT_NEAR(scene.lights[1].outerHalfAngle, glm::radians(30.0f), 1e-6f);
  EXPECT_NEAR(scene.lights[1].innerHalfAngle, glm::radians(20.0f), 1e-6f);
  EXPECT_EQ(scene.lights[1].range, 0.0f);
  EXPECT_EQ(scene.lights[2].type, LightType::Sun);
  EXPECT_EQ(scene.lights[2].wsDirection, glm::vec3(0.0f, -1.0f, 0.0f));

  const std::vector<std::pair<std::string, std::string>> bad = {
      {R"([{"type": "laser", "position": [0, 1, 0]}])", "lights[0].type must be \"point\", \"spot\" or \"directional\""},
      {R"([{"type": "point"}])", "lights[0].position is required for a point light"},
      {R"([{"type": "point", "position": [0, 1, 0], "range": -1}])", "lights[0].range must be a number in [0, 1e+09]"},
      {R"([{"type": "spot", "position": [0, 1, 0], "innerAngleDegrees": 40, "outerAngleDegrees": 30}])",
       "lights[0].innerAngleDegrees must be a number in [0, 30"},
      {R"([{"type": "spot", "position": [0, 1, 0], "outerAngleDegrees": 120}])", "lights[0].outerAngleDegrees must be a number in [0.01, 90]"},
      {R"([{"type": "directional", "direction": [0, 0, 0]}])", "lights[0].direction must not be zero"},
      {R"({"type": "point"})", "lights must be an array"},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string path = folder + "/bad" + std::to_string(i) + ".json";
    std::ofstream(path) << R"({"models": [{"file": "quad.glb"}], "lights": )" << bad[i].first << "}";
    EXPECT_NE(loadError(path).find(bad[i].second), std::string::npos) << bad[i].first << ": " << loadError(path);
  }
}

// The quad with KHR_lights_punctual lights added at nodes of its scene: `lights` the extension's
// list, `placed` (light index, node translation, node rotation quaternion x, y, z, w) the nodes.
std::string withPunctualLights(const nlohmann::json& lights, const std::vector<std::pair<int, nlohmann::json>>& placed) {
  nlohmann::json g = nlohmann::json::parse(test::texturedQuad().gltfWithDataUri());
  g["extensionsUsed"] = {"KHR_lights_punctual"};
  g["extensions"]["KHR_lights_punctual"]["lights"] = lights;
  for (const auto& [light, node] : placed) {
    nlohmann::json n = node;
    n["extensions"]["KHR_lights_punctual"]["light"] = light;
    g["nodes"].push_back(n);
    g["scenes"][0]["nodes"].push_back(g["nodes"].size() - 1);
  }
  return g.dump();
}

// KHR_lights_punctual: type, colour, intensity, range and cone angles as the file has them, at the
// node's position and looking down its -z; nothing noted as ignored any more.
TEST(SceneLights, PunctualLightsLoadFromAGltfFile) {
  const std::string folder = test::makeTempFolder("gltf-lights");
  const nlohmann::json lights = nlohmann::json::array(
      {{{"type", "point"}, {"color", {1.0, 0.8, 0.6}}, {"intensity", 40.0}, {"range", 12.0}, {"name", "lamp"}},
       {{"type", "spot"}, {"spot", {{"innerConeAngle", 0.3}, {"outerConeAngle", 0.6}}}},
       {{"type", "directional"}, {"intensity", 3.0}}});
  // Rotated 90 degrees about x: -z turns to -y (down).
  const double h = std::sqrt(0.5);
  std::ofstream(folder + "/lit.gltf") << withPunctualLights(
      lights, {{0, {{"translation", {1.0, 2.0, 3.0}}}}, {1, {{"translation", {0.0, 5.0, 0.0}}, {"rotation", {-h, 0.0, 0.0, h}}}}, {2, nlohmann::json::object()}});
  SceneFileOptions noGround;
  noGround.ground = false;
  const LoadedSceneFile loaded = loadSceneFile(folder + "/lit.gltf", noGround);
  const std::vector<Light>& l = loaded.scene.lights;
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[0].type, LightType::Point);
  EXPECT_EQ(l[0].wsPosition, glm::vec3(1.0f, 2.0f, 3.0f));
  EXPECT_NEAR(glm::distance(l[0].color, glm::vec3(1.0f, 0.8f, 0.6f)), 0.0f, 1e-6f);
  EXPECT_EQ(l[0].intensity, 40.0f);
  EXPECT_EQ(l[0].range, 12.0f);
  EXPECT_EQ(l[1].type, LightType::Spot);
  EXPECT_NEAR(glm::distance(l[1].wsDirection, glm::vec3(0.0f, -1.0f, 0.0f)), 0.0f, 1e-5f);
  EXPECT_NEAR(l[1].innerHalfAngle, 0.3f, 1e-6f);
  EXPECT_NEAR(l[1].outerHalfAngle, 0.6f, 1e-6f);
  EXPECT_EQ(l[1].range, 0.0f) << "an absent range is unbounded";
  EXPECT_EQ(l[2].type, LightType::Sun);
  EXPECT_EQ(l[2].wsDirection, glm::vec3(0.0f, 0.0f, -1.0f));
  for (const std::string& note : loaded.notes) EXPECT_EQ(note.find("KHR_lights_punctual"), std::string::npos) << note;

  const std::vector<std::pair<std::string, std::string>> bad = {
      {withPunctualLights(lights, {{7, nlohmann::json::object()}}), "KHR_lights_punctual light 7 does not exist"},
      {withPunctualLights(nlohmann::json::array({{{"type", "spot"}, {"spot", {{"innerConeAngle", 0.7}, {"outerConeAngle", 0.6}}}}}),
                          {{0, nlohmann::json::object()}}),
       "KHR_lights_punctual light 0: the spot's cone needs 0 <= inner < outer <= 90 degrees"},
      {withPunctualLights(nlohmann::json::array({{{"type", "point"}, {"intensity", -2.0}}}), {{0, nlohmann::json::object()}}),
       "KHR_lights_punctual light 0: intensity must be a number in [0, 1e6], got -2"},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string path = folder + "/bad" + std::to_string(i) + ".gltf";
    std::ofstream(path) << bad[i].first;
    EXPECT_NE(loadError(path).find(bad[i].second), std::string::npos) << loadError(path);
  }
}

// Values that used to fall back to a default or make a light or surface vanish without a word
// are refused by name: wrongly typed light and material values (tinygltf read "x" as the
// default), a cutoff above 1, a zero quaternion, a light at a singular node transform, a spot
// without its cone; a file requiring KHR_lights_punctual loads. In scene JSON a field meaningless
// for the light's type is refused, a lamp's radius noted (the lamps' shadows are hard).
TEST(SceneLights, SilentDefaultsAreRefusedByName) {
  const std::string folder = test::makeTempFolder("gltf-silent");
  const nlohmann::json point = nlohmann::json::array({{{"type", "point"}}});
  auto withMaterial = [](const char* key, nlohmann::json value) {
    nlohmann::json g = nlohmann::json::parse(test::texturedQuad().gltfWithDataUri());
    g["materials"][0][key] = std::move(value);
    return g.dump();
  };
  const std::vector<std::pair<std::string, std::string>> bad = {
      {withPunctualLights(nlohmann::json::array({{{"type", "point"}, {"intensity", "x"}}}), {{0, nlohmann::json::object()}}),
       "KHR_lights_punctual.lights[0].intensity must be a number, not \"x\""},
      {withPunctualLights(nlohmann::json::array({{{"type", "point"}, {"color", "red"}}}), {{0, nlohmann::json::object()}}),
       "KHR_lights_punctual.lights[0].color must be 3 numbers, not \"red\""},
      {withPunctualLights(nlohmann::json::array({{{"intensity", 2.0}}}), {{0, nlohmann::json::object()}}),
       "KHR_lights_punctual.lights[0].type is missing"},
      {withPunctualLights(nlohmann::json::array({{{"type", "spot"}}}), {{0, nlohmann::json::object()}}),
       "KHR_lights_punctual.lights[0] is a spot light without its \"spot\" cone"},
      {withPunctualLights(point, {{0, {{"matrix", std::vector<double>(16, 0.0)}}}}), "its transform is singular"},
      {withPunctualLights(nlohmann::json::array({{{"type", "spot"}, {"spot", nlohmann::json::object()}}}),
                          {{0, {{"rotation", {0.0, 0.0, 0.0, 0.0}}}}}),
       ".rotation is a zero quaternion"},
      {withMaterial("alphaCutoff", "x"), "materials[0].alphaCutoff must be a number, not \"x\""},
      {withMaterial("alphaCutoff", 1.5), "materials[0].alphaCutoff 1.5 is outside 0..1"},
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::string path = folder + "/bad" + std::to_string(i) + ".gltf";
    std::ofstream(path) << bad[i].first;
    EXPECT_NE(loadError(path).find(bad[i].second), std::string::npos) << bad[i].second << ": " << loadError(path);
  }
  nlohmann::json required = nlohmann::json::parse(withPunctualLights(point, {{0, nlohmann::json::object()}}));
  required["extensionsRequired"] = {"KHR_lights_punctual"};
  std::ofstream(folder + "/required.gltf") << required.dump();
  EXPECT_EQ(loadError(folder + "/required.gltf"), "");

  std::ofstream(folder + "/odd.gltf") << withPunctualLights(
      nlohmann::json::array({{{"type", "directional"}, {"range", 5.0}}, {{"type", "point"}, {"spot", {{"outerConeAngle", 0.5}}}}}),
      {{0, nlohmann::json::object()}, {1, nlohmann::json::object()}});
  const LoadedSceneFile odd = loadSceneFile(folder + "/odd.gltf");
  std::string said;
  for (const std::string& note : odd.notes) said += note + "\n";
  EXPECT_NE(said.find("KHR_lights_punctual.lights[0].range means nothing for a directional light: ignored"), std::string::npos) << said;
  EXPECT_NE(said.find("KHR_lights_punctual.lights[1].spot means nothing for a point light: ignored"), std::string::npos) << said;

  test::texturedQuad().writeGlb(folder + "/quad.glb");
  const std::vector<std::pair<std::string, std::string>> meaningless = {
      {R"({"type": "directional", "position": [0, 1, 0]})", "lights[0].position means nothing for a directional light"},
      {R"({"type": "directional", "range": 5})", "lights[0].range means nothing for a directional light"},
      {R"({"type": "point", "position": [0, 1, 0], "outerAngleDegrees": 30})", "lights[0].outerAngleDegrees means nothing for a point light"},
      {R"({"type": "point", "position": [0, 1, 0], "direction": [0, -1, 0]})", "lights[0].direction means nothing for a point light"}};
  for (std::size_t i = 0; i < meaningless.size(); ++i) {
    const std::string path = folder + "/meaningless" + std::to_string(i) + ".json";
    std::ofstream(path) << R"({"models": [{"file": "quad.glb"}], "lights": [)" << meaningless[i].first << "]}";
    EXPECT_NE(loadError(path).find(meaningless[i].second), std::string::npos) << loadError(path);
  }
  std::ofstream(folder + "/radius.json") << R"({"models": [{"file": "quad.glb"}], "lights": [{"type": "point", "position": [0, 1, 0], "radius": 0.2}]})";
  const LoadedSceneFile radius = loadSceneFile(folder + "/radius.json");
  ASSERT_EQ(radius.notes.size(), 1u);
  EXPECT_NE(radius.notes[0].find("lights[0].radius: the lamps' shadows are hard"), std::string::npos) << radius.notes[0];
}

// A note many files share is one line that says how many (a 103-file scene printed the same two
// notes 103 times each); a note of one file keeps its "FILE: " form.
TEST(SceneFile, ANoteManyFilesShareIsSaidOnce) {
  const std::string folder = test::makeTempFolder("shared-notes");
  nlohmann::json quad = nlohmann::json::parse(test::texturedQuad().gltfWithDataUri());
  quad["materials"][0]["normalTexture"] = {{"index", 0}};
  nlohmann::json scene;
  for (int i = 0; i < 5; ++i) {
    const std::string name = "quad" + std::to_string(i) + ".gltf";
    std::ofstream(folder + "/" + name) << quad.dump();
    scene["models"].push_back({{"file", name}, {"translation", {3.0 * i, 0.0, 0.0}}});
  }
  std::ofstream(folder + "/many.json") << scene.dump();
  const LoadedSceneFile loaded = loadSceneFile(folder + "/many.json");
  int said = 0;
  for (const std::string& note : loaded.notes)
    if (note.find("maps were ignored") != std::string::npos) {
      ++said;
      EXPECT_NE(note.find("(5 files: " + folder + "/quad0.gltf, " + folder + "/quad1.gltf, " + folder + "/quad2.gltf and 2 more)"),
                std::string::npos)
          << note;
    }
  EXPECT_EQ(said, 1);
  // The files are read at once, on every core: a bad one is still the first named in the list's
  // order (quad1 and quad3 broken, quad1 reported), and the scene is the same as read one by one.
  std::ofstream(folder + "/quad1.gltf") << "{ not json";
  std::ofstream(folder + "/quad3.gltf") << "{ also not";
  try {
    loadSceneFile(folder + "/many.json");
    ADD_FAILURE() << "a broken model loaded";
  } catch (const AssetError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(folder + "/quad1.gltf: ", 0), 0u) << e.what();
  }
  EXPECT_EQ(loaded.scene.staticMeshes.size(), 6u) << "five quads and the ground";
  const LoadedSceneFile one = loadSceneFile(folder + "/quad0.gltf");
  ASSERT_FALSE(one.notes.empty());
  EXPECT_EQ(one.notes.front().rfind(folder + "/quad0.gltf: ", 0), 0u) << one.notes.front();
}

// export writes Scene::lights as KHR_lights_punctual, and the importer reads back what it wrote:
// the default scene's twelve lamps, field by field.
TEST(SceneLights, ExportedLampsRoundTripThroughKhrLightsPunctual) {
  const std::string folder = test::makeTempFolder("lights-export");
  ASSERT_EQ(test::runShadowfit({"export", "--scene", "default", "--lights", "12", "--out", folder + "/lit.glb"}).exitCode, 0);
  SceneFileOptions noGround;
  noGround.ground = false;
  const std::vector<Light> read = loadSceneFile(folder + "/lit.glb", noGround).scene.lights;
  const std::vector<Light> written = defaultSceneLamps(12);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t k = 0; k < read.size(); ++k) {
    EXPECT_EQ(read[k].type, written[k].type) << k;
    EXPECT_NEAR(glm::distance(read[k].wsPosition, written[k].wsPosition), 0.0f, 1e-5f) << k;
    if (written[k].type == LightType::Spot) {
      EXPECT_NEAR(glm::distance(read[k].wsDirection, written[k].wsDirection), 0.0f, 1e-5f) << k;
      EXPECT_NEAR(read[k].innerHalfAngle, written[k].innerHalfAngle, 1e-6f) << k;
      EXPECT_NEAR(read[k].outerHalfAngle, written[k].outerHalfAngle, 1e-6f) << k;
    }
    EXPECT_EQ(read[k].range, written[k].range) << k;
    EXPECT_EQ(read[k].intensity, written[k].intensity) << k;
    EXPECT_NEAR(glm::distance(read[k].color, written[k].color), 0.0f, 1e-6f) << k;
  }
}

// --lights on the command line: the default scene's lamps, listed by info; out of range a usage
// error; on a scene file an error naming the option (a file's lights are its own).
TEST(SceneLights, TheCommandLineAddsTheDefaultScenesLamps) {
  const test::CommandResult r = test::runShadowfit({"info", "--scene", "default", "--lights", "12"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("lights:           12 (8 point, 4 spot, 0 directional)"), std::string::npos) << r.out;
  EXPECT_EQ(test::runShadowfit({"render", "--lights", "65"}).exitCode, 2);
  const std::string folder = test::makeTempFolder("lights-cli");
  test::texturedQuad().writeGlb(folder + "/quad.glb");
  const test::CommandResult file = test::runShadowfit({"info", "--scene", folder + "/quad.glb", "--lights", "3"});
  EXPECT_EQ(file.exitCode, 1);
  EXPECT_NE(file.err.find("--lights applies to the built-in default scene"), std::string::npos) << file.err;
}

}  // namespace
}  // namespace shadowfit
