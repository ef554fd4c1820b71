// A frame is a function of t: rendering it twice gives the same PNG bytes, other times differ.
#include "render/renderer.hpp"
#include "report/image.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace shadowfit {
namespace {

std::vector<char> renderPng(const Scene& scene, LightType light, double t, const std::string& folder) {
  RenderSettings settings;
  settings.width = 256;
  settings.height = 144;
  settings.fit.shadowResolution = 512;
  settings.fit.light = light;
  settings.inset = true;
  Renderer renderer(scene, settings);
  renderer.render(t);
  const std::string path = folder + "/frame.png";
  writePng(path, renderer.readColor());
  return test::readFileBytes(path);
}

TEST(RenderDeterminism, SameFrameTwiceIsByteIdentical) {
  test::glContext();
  const Scene scene = makeDefaultScene();
  const std::string folder = test::makeTempFolder("determinism");
  for (LightType light : {LightType::Sun, LightType::Spot}) {
    const std::vector<char> a = renderPng(scene, light, 11.3, folder);
    const std::vector<char> b = renderPng(scene, light, 11.3, folder);
    ASSERT_GT(a.size(), 1000u);
    EXPECT_EQ(a, b) << toString(light);
    EXPECT_NE(a, renderPng(scene, light, 11.4, folder)) << toString(light);
  }
}

TEST(RenderDeterminism, ShadowsAreVisibleInTheDefaultScene) {
  // The close-up: a good share of the ground in view is in shadow, and a good share lit.
  test::glContext();
  const Scene scene = makeDefaultScene();
  RenderSettings settings;
  settings.width = 256;
  settings.height = 144;
  settings.fit.shadowResolution = 1024;
  Renderer renderer(scene, settings);
  renderer.render(12.0);
  const Image image = renderer.readColor();
  int dark = 0, bright = 0;
  for (int y = image.height / 2; y < image.height; ++y)  // lower half: ground
    for (int x = 0; x < image.width; ++x) {
      const double g = test::srgbToLinear(image.pixel(x, y)[1]);
      dark += g < 0.15 ? 1 : 0;
      bright += g > 0.4 ? 1 : 0;
    }
  const int total = image.width * image.height / 2;
  EXPECT_GT(dark, total / 100);
  EXPECT_GT(bright, total / 5);
}

}  // namespace
}  // namespace shadowfit
