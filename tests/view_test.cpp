// `shadowfit view` without a person: scripts parse (and bad lines are named), the camera
// controller moves as dragged, there is a clear error without a display, and under Xvfb a script
// that switches technique and moves the camera yields screenshots that show the scene and the
// panel and change with the technique.
#include "scene/scene_lights.hpp"
#include "test_support.hpp"
#include "lamps/lamp_layout.hpp"
#include "view/camera_controller.hpp"
#include "view/viewer_state.hpp"
#include "view/input_script.hpp"

#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace shadowfit {
namespace {

// `shadowfit view ARGUMENTS --script FOLDER/script.txt` on a virtual display (Xvfb).
test::CommandResult viewUnderXvfb(const std::string& folder, std::vector<std::string> arguments) {
  arguments.insert(arguments.begin(), "view");
  arguments.insert(arguments.end(), {"--script", folder + "/script.txt"});
  return test::runShadowfit(arguments, {"xvfb-run", "-a", "-s", "-screen 0 800x600x24"});
}

// Pixels of the layer overlay's colour (red, green, blue), lit or in its shadowed shade.
int pixelsInLayerColour(const test::RgbImage& image, int red, int green, int blue) {
  auto close = [](int a, int c) { return std::abs(a - c) < 30 || std::abs(a - c * 55 / 100) < 20; };
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      n += close(p[0], red) && close(p[1], green) && close(p[2], blue) ? 1 : 0;
    }
  return n;
}

TEST(ViewScript, ParsesEventsInFrameOrder) {
  const std::vector<ScriptEvent> events = parseInputScript(
      "# comment\n"
      "5 key 3\n"
      "2 mouse-down left 10 20   # drag\n"
      "3 mouse-move 30 40\n"
      "4 mouse-up left 30 40\n"
      "6 key-down w\n7 key-up w\n8 scroll -1.5\n9 screenshot out/a.png\n10 quit\n",
      "s.txt");
  ASSERT_EQ(events.size(), 9u);
  EXPECT_EQ(events[0].type, ScriptEvent::Type::MouseDown);
  EXPECT_EQ(events[0].button, GLFW_MOUSE_BUTTON_LEFT);
  EXPECT_EQ(events[0].position, glm::vec2(10, 20));
  EXPECT_EQ(events[3].type, ScriptEvent::Type::Key);
  EXPECT_EQ(events[3].key, GLFW_KEY_3);
  EXPECT_EQ(events[4].key, GLFW_KEY_W);
  EXPECT_FLOAT_EQ(events[6].scroll, -1.5f);
  EXPECT_EQ(events[7].file, "out/a.png");
  EXPECT_EQ(events[8].type, ScriptEvent::Type::Quit);
}

// Huge pointer positions are clamped, and a drag across them stays a finite turn.
TEST(ViewScript, HugeMouseCoordinatesKeepTheCameraFinite) {
  const std::vector<ScriptEvent> events =
      parseInputScript("1 mouse-down left 0 0\n2 mouse-move 3e38 -3e38\n3 mouse-up left 3e38 -3e38\n", "s.txt");
  EXPECT_EQ(events[1].position, glm::vec2(kMaxScriptPixels, -kMaxScriptPixels));
  CameraController camera;
  camera.startFrom(CameraPose{});
  camera.mode = CameraMode::Orbit;
  for (int i = 0; i < 100; ++i) camera.drag(events[1].position);
  const CameraPose pose = camera.pose();
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(std::isfinite(pose.wsEye[k])) << k;
    EXPECT_TRUE(std::isfinite(pose.wsTarget[k])) << k;
  }
  EXPECT_GT(glm::length(pose.wsTarget - pose.wsEye), 1e-3f);
}

TEST(ViewScript, BadLinesAreNamedWithFileAndLine) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"1 key 3\nx key 3\n", "s.txt:2: expected a frame number, got 'x'"},
      {"1 jump\n", "s.txt:1: unknown event 'jump'"},
      {"1 key ctrl\n", "s.txt:1: unknown key 'ctrl'"},
      {"1 mouse-down side 1 2\n", "s.txt:1: unknown mouse button 'side'"},
      {"1 mouse-move 1\n", "s.txt:1: expected X Y"},
      {"1 quit now\n", "s.txt:1: unexpected 'now'"},
      {"-1 quit\n", "s.txt:1: expected a frame number"},
  };
  for (const auto& [text, message] : cases) {
    try {
      parseInputScript(text, "s.txt");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(ViewCamera, OrbitKeepsItsDistanceAndFlyMovesAlongTheView) {
  CameraController c;
  c.mode = CameraMode::Orbit;
  c.startFrom(CameraPose{{0.0f, 2.0f, 8.0f}, {0.0f, 1.0f, 0.0f}, 0.9f});
  const float distance = glm::length(c.pose().wsEye - c.pose().wsTarget);
  c.drag({200.0f, -50.0f});
  EXPECT_NEAR(glm::length(c.pose().wsEye - c.pose().wsTarget), distance, 1e-4f);
  EXPECT_GT(glm::length(c.pose().wsEye - glm::vec3(0.0f, 2.0f, 8.0f)), 1.0f);  // it turned
  EXPECT_EQ(c.pose().wsTarget, glm::vec3(0.0f, 1.0f, 0.0f));
  c.scroll(3.0f);
  EXPECT_LT(glm::length(c.pose().wsEye - c.pose().wsTarget), distance);  // scrolling in: closer

  CameraController fly;
  fly.mode = CameraMode::Fly;
  fly.startFrom(CameraPose{{0.0f, 1.0f, 5.0f}, {0.0f, 1.0f, 0.0f}, 0.9f});
  fly.move({1.0f, 0.0f, 0.0f}, 1.0f);  // forward for a second
  const CameraPose p = fly.pose();
  EXPECT_NEAR(p.wsEye.x, 0.0f, 1e-5f);
  EXPECT_NEAR(p.wsEye.y, 1.0f, 1e-5f);
  EXPECT_NEAR(p.wsEye.z, 5.0f - fly.flySpeed(), 1e-4f);
}

// The lamps' switch (G, and the panel's section): the rules in turn at their usual sizes, the
// filter kept, and nothing the lamps' rules refuse.
// The panel's lamp count: the first N of the scene's spot and point lights are shaded (the sun
// always), clamped to what the scene holds; a change rebuilds the renderer.
TEST(ViewState, TheLampCountKeepsTheFirstLampsAndTheSun) {
  std::vector<Light> lights = defaultSceneLamps(5);
  Light sun;
  lights.insert(lights.begin() + 2, sun);
  ViewerState state;
  state.lampsAvailable = 5;
  EXPECT_EQ(state.shadedLights(lights).size(), 6u) << "all by default";
  state.dirty = false;
  state.setLampCount(5);
  EXPECT_FALSE(state.dirty) << "all of them already";
  state.setLampCount(2);
  EXPECT_TRUE(state.dirty);
  const std::vector<Light> two = state.shadedLights(lights);
  ASSERT_EQ(two.size(), 3u);
  EXPECT_EQ(two[0].wsPosition, lights[0].wsPosition);
  EXPECT_EQ(two[1].wsPosition, lights[1].wsPosition);
  EXPECT_EQ(two[2].type, LightType::Sun);
  state.setLampCount(99);
  EXPECT_EQ(state.lampCount, 5);
  state.setLampCount(-3);
  EXPECT_EQ(state.lampCount, 0);
  EXPECT_EQ(state.shadedLights(lights).size(), 1u);
}

TEST(ViewState, TheLampKeyCyclesTheRulesAndBadLampSettingsAreRefused) {
  ViewerState state;
  state.settings.lamps = *parseLampShadows("atlas@4096/pcf5");
  std::vector<std::string> seen;
  for (int i = 0; i < 5; ++i) {
    state.dirty = false;
    state.cycleLampRule();
    EXPECT_TRUE(state.dirty);
    seen.push_back(toString(state.settings.lamps));
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"fit-atlas@8192/pcf5", "fit-atlas@8192/pcf5+shadowed", "none", "per-light@1024/pcf5",
                                             "atlas@8192/pcf5"}));
  LampShadowSettings bad = state.settings.lamps;
  bad.resolution = 5000;
  state.dirty = false;
  EXPECT_FALSE(state.setLampShadows(bad));
  bad = state.settings.lamps;
  bad.filter = *ShadowFilter::parse("evsm");
  EXPECT_FALSE(state.setLampShadows(bad));
  bad = state.settings.lamps;
  bad.keepShadowed = true;  // the atlas fits nothing
  EXPECT_FALSE(state.setLampShadows(bad));
  EXPECT_FALSE(state.dirty);
  EXPECT_EQ(toString(state.settings.lamps), "atlas@8192/pcf5");
}

TEST(View, WithoutADisplaySaysWhatToDo) {
  const test::CommandResult r = test::runShadowfit({"view", "--frames", "1"}, {"env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("shadowfit render"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
}

TEST(View, BadScriptIsRefusedBeforeAWindowOpens) {
  const std::string folder = test::makeTempFolder("view-bad-script");
  std::ofstream(folder + "/s.txt") << "1 key 3\n2 dance\n";
  const test::CommandResult r = test::runShadowfit({"view", "--script", folder + "/s.txt"}, {"env", "-u", "DISPLAY"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_NE(r.err.find(folder + "/s.txt:2: unknown event 'dance'"), std::string::npos) << r.err;
  // Not regular files: refused at once, not read until memory runs out or blocked on forever.
  ASSERT_EQ(std::system(("mkfifo '" + folder + "/fifo'").c_str()), 0);
  for (const std::string& path : {std::string("/dev/zero"), folder + "/fifo"}) {
    const test::CommandResult special = test::runShadowfit({"view", "--script", path}, {"timeout", "20", "env", "-u", "DISPLAY"});
    EXPECT_EQ(special.exitCode, 1) << path << ": " << special.err;
    EXPECT_NE(special.err.find("is not a regular file"), std::string::npos) << special.err;
  }
}

// Standard deviation of the luminance in the rectangle: 0 for a blank region.
double contrast(const test::RgbImage& image, int x0, int y0, int x1, int y1) {
  double sum = 0.0, sum2 = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = image.at(x, y);
      const double l = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      sum += l, sum2 += l * l, ++n;
    }
  const double mean = sum / n;
  return std::sqrt(std::max(0.0, sum2 / n - mean * mean));
}

double meanDifference(const test::RgbImage& a, const test::RgbImage& b, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::size_t i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) + static_cast<std::size_t>(x)) + static_cast<std::size_t>(c);
        sum += std::abs(static_cast<int>(a.pixels[i]) - static_cast<int>(b.pixels[i]));
      }
  return sum / (3.0 * (x1 - x0) * (y1 - y0));
}

TEST(View, ScriptedSessionUnderXvfbShowsSceneAndPanelAndFollowsTheTechnique) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing (Debian xvfb, installed by the test set-up)";
  const std::string folder = test::makeTempFolder("view-xvfb");
  // Close-up of the walker (t = 12): basic, then fit-shadowed, then the camera dragged round.
  std::ofstream(folder + "/script.txt") << "0 key space          # pause the animation\n"
                                           "0 key 1\n"
                                           "3 screenshot " << folder << "/basic.png\n"
                                           "4 key 3\n"
                                           "7 screenshot " << folder << "/fit.png\n"
                                           "8 mouse-down left 100 200\n"
                                           "9 mouse-move 160 210\n"
                                           "10 mouse-up left 160 210\n"
                                           "12 quit\n";
  const test::CommandResult r =
      viewUnderXvfb(folder, {"--size", "640x360", "--time", "12", "--technique", "fit-shadowed@512", "--screenshot", folder + "/last.png"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("viewed 13 frames"), std::string::npos) << r.out;
  const test::RgbImage basic = test::readRgb(folder + "/basic.png"), fit = test::readRgb(folder + "/fit.png"),
                       moved = test::readRgb(folder + "/last.png");
  for (const test::RgbImage* image : {&basic, &fit, &moved}) {
    ASSERT_EQ(image->width, 640);
    ASSERT_EQ(image->height, 360);
  }
  // The panel (top right) and the scene (left of it) both hold a picture, not a flat colour.
  EXPECT_GT(contrast(basic, 440, 10, 630, 120), 20.0) << "panel";
  EXPECT_GT(contrast(basic, 10, 40, 280, 350), 8.0) << "scene";
  // The technique changes the scene's shadows (and the panel's technique line); the drag moves it.
  EXPECT_GT(meanDifference(basic, fit, 10, 40, 280, 350), 0.2);
  EXPECT_GT(meanDifference(fit, moved, 10, 40, 280, 350), 2.0);
}

TEST(View, LayerKeysShowCascadesColouredByTheLayerThatServesEachPixel) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing (Debian xvfb, installed by the test set-up)";
  const std::string folder = test::makeTempFolder("view-layers");
  // csm (key 4) starts at four layers; P colours each receiver by its layer (MJP's cascade view).
  std::ofstream(folder + "/script.txt") << "0 key space\n0 key tab\n0 key 4\n2 key p\n4 screenshot " << folder
                                        << "/layers.png\n5 quit\n";
  const test::CommandResult r = viewUnderXvfb(folder, {"--size", "480x270", "--time", "4", "--technique", "fit-shadowed@256"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const test::RgbImage image = test::readRgb(folder + "/layers.png");
  ASSERT_EQ(image.width, 480);
  // Pixels in the first two layers' colours, both present in the view.
  EXPECT_GT(pixelsInLayerColour(image, 230, 60, 60), 500);
  EXPECT_GT(pixelsInLayerColour(image, 70, 190, 70), 500);
}

// L steps sun, spot, point: with the point light, P colours each receiver by the cube face that
// serves it; the lamp among the columns lights the view through several faces.
TEST(View, LightKeyReachesThePointLightWhoseFacesServeTheView) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing (Debian xvfb, installed by the test set-up)";
  const std::string folder = test::makeTempFolder("view-point");
  std::ofstream(folder + "/script.txt") << "0 key space\n0 key tab\n0 key 2\n1 key l\n2 key l\n3 key p\n5 screenshot "
                                        << folder << "/faces.png\n6 quit\n";
  const test::CommandResult r = viewUnderXvfb(folder, {"--size", "480x270", "--time", "3", "--technique", "fit-shadowed@256"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const test::RgbImage image = test::readRgb(folder + "/faces.png");
  ASSERT_EQ(image.width, 480);
  const int colours[6][3] = {{230, 60, 60}, {70, 190, 70}, {70, 110, 235}, {235, 200, 50}, {200, 80, 220}, {60, 200, 210}};
  int facesSeen = 0;
  for (const auto& c : colours) facesSeen += pixelsInLayerColour(image, c[0], c[1], c[2]) > 300 ? 1 : 0;
  EXPECT_GE(facesSeen, 4);
}

// With the point light, a right drag moves the lamp: dragged down toward the ground, its shadows
// change across the view.
TEST(View, RightDragMovesThePointLightsLamp) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing (Debian xvfb, installed by the test set-up)";
  const std::string folder = test::makeTempFolder("view-lamp");
  std::ofstream(folder + "/script.txt") << "0 key space\n0 key tab\n2 screenshot " << folder
                                        << "/before.png\n3 mouse-down right 200 100\n4 mouse-move 200 200\n"
                                           "5 mouse-up right 200 200\n7 screenshot "
                                        << folder << "/after.png\n8 quit\n";
  const test::CommandResult r =
      viewUnderXvfb(folder, {"--light", "point", "--size", "320x180", "--time", "3", "--technique", "fit-shadowed@256"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const test::RgbImage before = test::readRgb(folder + "/before.png"), after = test::readRgb(folder + "/after.png");
  ASSERT_EQ(before.width, 320);
  ASSERT_EQ(after.width, 320);
  int changed = 0;
  for (int y = 0; y < before.height; ++y)
    for (int x = 0; x < before.width; ++x) {
      const unsigned char *a = before.at(x, y), *b = after.at(x, y);
      changed += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 30 ? 1 : 0;
    }
  EXPECT_GT(changed, before.width * before.height / 50) << "the lamp (2 m lower) changed too little";
}

// M steps the smooth characters from their flat cage to patches: the serpent's outline and its
// shadow on the wall change.
TEST(View, TessellationKeyTurnsTheFlatCageIntoPatches) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing (Debian xvfb, installed by the test set-up)";
  const std::string folder = test::makeTempFolder("view-tess");
  std::ofstream(folder + "/script.txt") << "0 key space\n0 key tab\n2 screenshot " << folder << "/flat.png\n3 key m\n5 screenshot "
                                        << folder << "/patches.png\n6 quit\n";
  const test::CommandResult r = viewUnderXvfb(
      folder, {"--scene", "smooth", "--tess", "flat", "--size", "320x180", "--time", "8", "--technique", "fit-shadowed@1024"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const test::RgbImage flat = test::readRgb(folder + "/flat.png"), patches = test::readRgb(folder + "/patches.png");
  ASSERT_EQ(flat.width, 320);
  ASSERT_EQ(patches.width, 320);
  EXPECT_GT(meanDifference(flat, patches, 0, 0, 320, 180), 0.5);
}

TEST(View, ErrorOverlayMarksTheReceiversThatFlippedSinceTheStepBefore) {
  ASSERT_EQ(std::system("command -v xvfb-run >/dev/null"), 0) << "xvfb-run is missing (Debian xvfb, installed by the test set-up)";
  const std::string folder = test::makeTempFolder("view-flips");
  // On the path at t = 4 the camera sweeps in: fit-visible's free crop (key 2, +nosnap)
  // shimmers.
  std::ofstream(folder + "/script.txt") << "0 key space\n0 key tab\n0 key 2\n2 key e\n4 screenshot " << folder
                                        << "/flips.png\n5 quit\n";
  const test::CommandResult r =
      viewUnderXvfb(folder, {"--size", "480x270", "--time", "4", "--technique", "fit-shadowed@1024+nosnap"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const test::RgbImage image = test::readRgb(folder + "/flips.png");
  ASSERT_EQ(image.width, 480);
  int yellow = 0, grey = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const unsigned char* p = image.at(x, y);
      yellow += p[0] > 230 && std::abs(p[1] - 210) < 25 && p[2] < 40 ? 1 : 0;
      grey += std::abs(p[0] - 190) < 6 && std::abs(p[1] - 190) < 6 && std::abs(p[2] - 190) < 6 ? 1 : 0;
    }
  EXPECT_GT(grey, 10000) << "no error map";  // correct lit receivers
  EXPECT_GT(yellow, 10) << "no flips marked";
}

}  // namespace
}  // namespace shadowfit
