// The built-in atrium (issue 43): enclosed galleries around a courtyard open to the sky, thin
// banners, alpha-tested foliage of high frequency, sixteen lamps (some close to the walls), the
// walker crossing the courtyard, and views where nearly every visible pixel receives shadow,
// against the default plaza where most of the view is lit.
#include "reference/ray_scene.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace shadowfit {
namespace {

TEST(Atrium, GalleriesAreRoofedAndTheCourtyardIsOpenToTheSky) {
  const Scene scene = makeAtriumScene();
  ASSERT_TRUE(makeBuiltinScene("atrium"));
  RayScene rays(scene);
  rays.update(scene.evaluate(0.0));
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  // Open above the courtyard (away from the walker's lap and the pots), roofed over both storeys
  // of every gallery: the first floor at 4.5 m, the roof at 9 m.
  EXPECT_LT(rays.firstHit({0.0f, 0.05f, 4.0f}, up), 0.0f);
  for (const glm::vec3 gallery : {glm::vec3(7.0f, 0.05f, 0.0f), glm::vec3(-7.0f, 0.05f, 10.0f), glm::vec3(0.0f, 0.05f, 17.0f)}) {
    EXPECT_NEAR(rays.firstHit(gallery, up), 4.45f, 0.01f) << gallery.x << ", " << gallery.z;
    EXPECT_NEAR(rays.firstHit(gallery + glm::vec3(0.0f, 4.8f, 0.0f), up), 9.0f - 4.85f, 0.01f) << gallery.x << ", " << gallery.z;
  }
  // Enclosed: every way out at eye height from a gallery meets a wall.
  for (const glm::vec3 out : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)})
    EXPECT_GT(rays.firstHit({7.0f, 1.7f, 0.5f}, out), 0.0f) << out.x << ", " << out.z;
  // The long axis: 30 m of courtyard and 38 m of gallery for a deep view.
  EXPECT_GT(rays.firstHit({7.0f, 1.7f, -18.5f}, {0.0f, 0.0f, 1.0f}), 37.0f);
}

TEST(Atrium, FoliageIsAlphaTestedAtAHighFrequencyAndTheLampsSitNearTheWalls) {
  const Scene scene = makeAtriumScene();
  ASSERT_EQ(scene.materials.size(), 1u);
  const Material& leaves = scene.materials.front();
  EXPECT_EQ(leaves.alphaMode, AlphaMode::Mask);
  const TextureImage& alpha = scene.textures.at(static_cast<std::size_t>(leaves.baseColorTexture));
  long covered = 0, edges = 0;
  for (int y = 0; y < alpha.height; ++y)
    for (int x = 0; x < alpha.width; ++x) {
      const auto at = [&](int u) { return alpha.rgba[(static_cast<std::size_t>(y) * alpha.width + static_cast<std::size_t>(u % alpha.width)) * 4 + 3] > 127; };
      covered += at(x) ? 1 : 0;
      edges += at(x) != at(x + 1) ? 1 : 0;
    }
  const double share = static_cast<double>(covered) / (alpha.width * alpha.height);
  EXPECT_GT(share, 0.3);
  EXPECT_LT(share, 0.7);
  EXPECT_GE(edges / alpha.height, 15) << "leaf edges per row (of kLeafTile, half a metre): high-frequency alpha";
  const auto foliage = std::find_if(scene.staticMeshes.begin(), scene.staticMeshes.end(), [](const StaticMeshSet& s) { return s.name == "foliage"; });
  ASSERT_NE(foliage, scene.staticMeshes.end());
  EXPECT_TRUE(scene.cutsOut(*foliage));
  const auto banners = std::find_if(scene.staticMeshes.begin(), scene.staticMeshes.end(), [](const StaticMeshSet& s) { return s.name == "banners"; });
  ASSERT_NE(banners, scene.staticMeshes.end());
  EXPECT_GE(banners->mesh.triangleCount(), 10u * 12u * 6u * 2u) << "ten pleated banners";

  ASSERT_GE(scene.lights.size(), 16u);
  int nearWall = 0, spots = 0;
  for (const Light& l : scene.lights) {
    spots += l.type == LightType::Spot ? 1 : 0;
    const float toWall = std::min(9.0f - std::abs(l.wsPosition.x), 19.0f - std::abs(l.wsPosition.z));
    nearWall += toWall <= 0.5f ? 1 : 0;
    EXPECT_GE(l.range, 6.0f);
    EXPECT_LE(l.range, 9.0f);
  }
  EXPECT_EQ(spots, 4);
  EXPECT_GE(nearWall, 8) << "sconces";
}

TEST(Atrium, TheWalkerCrossesTheCourtyard) {
  const Scene scene = makeAtriumScene();
  ASSERT_EQ(scene.characters.size(), 1u);
  std::vector<glm::vec3> roots;
  for (const double t : {0.0, 6.0, 12.0, 18.0}) roots.emplace_back(scene.evaluate(t).skinMatrices.front().front()[3]);
  for (const glm::vec3& r : roots) {
    EXPECT_LT(std::abs(r.x), 5.0f);
    EXPECT_LT(std::abs(r.z), 15.0f);
  }
  EXPECT_GT(glm::distance(roots[1], roots[3]), 15.0f) << "from one end of the courtyard to the other";
}

// Indoors nearly every visible pixel receives shadow; on the plaza most are lit (the truth of the
// sun, the deep view down the east arcade against the default path's first view).
TEST(Atrium, MostVisiblePixelsAreInShadowUnlikeThePlaza) {
  auto shadowedShare = [](const Scene& scene) {
    test::TracedRenderer traced(scene, test::smallFrame(FitTechnique::SceneBounds, 160, 90, 512));
    const test::TracedFrame f = traced.frame(0.0);
    const long receivers = std::count_if(f.truth.begin(), f.truth.end(), [](Truth t) { return t != Truth::NotReceiver; });
    const long shadowed = std::count(f.truth.begin(), f.truth.end(), Truth::Shadowed);
    return static_cast<double>(shadowed) / static_cast<double>(std::max(receivers, 1L));
  };
  const double atrium = shadowedShare(makeAtriumScene()), plaza = shadowedShare(makeDefaultScene());
  std::printf("sun-shadowed share of the receivers: atrium's deep view %.1f%%, the plaza's first view %.1f%%\n", 100.0 * atrium,
              100.0 * plaza);
  EXPECT_GT(atrium, 0.6);
  EXPECT_LT(plaza, 0.4);
}

}  // namespace
}  // namespace shadowfit
