// Smooth characters on the GPU (issue 16): the serpent's ACC patches tessellated in every pass.
// Watertight at any factor, the same coverage as Embree's exact Catmull-Clark surface, and pixel
// factors that follow the target (finer where the fit zooms in, coarser as the object recedes).
#include "reference/ray_scene.hpp"
#include "render/metrics_pass.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace shadowfit {
namespace {

// The smooth scene's serpent alone, seen from `eye` (a sky behind it, so coverage is geometry).
Scene serpentAlone(const glm::vec3& eye, const glm::vec3& target) {
  Scene scene = makeSmoothScene();
  scene.staticMeshes.clear();
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{eye, target, glm::radians(40.0f)}}});
  scene.finalize();
  return scene;
}

RenderSettings smoothFrame(const std::string& tess, FitTechnique technique = FitTechnique::SceneBounds) {
  RenderSettings s = test::smallFrame(technique, 320, 240, 1024);
  s.tessellation = *parseTessellation(tess);
  return s;
}

// Pixels that show no geometry while their four neighbours all do: what a crack between two
// patches looks like.
int pinholes(const PixelSamples& s) {
  int holes = 0;
  for (int y = 1; y + 1 < s.height; ++y)
    for (int x = 1; x + 1 < s.width; ++x) {
      if (s.isGeometry(s.index(x, y))) continue;
      if (s.isGeometry(s.index(x - 1, y)) && s.isGeometry(s.index(x + 1, y)) && s.isGeometry(s.index(x, y - 1)) &&
          s.isGeometry(s.index(x, y + 1)))
        ++holes;
    }
  return holes;
}

TEST(SmoothPatches, TessellationIsWatertightAtEveryFactor) {
  test::glContext();
  // Close enough that the body fills much of the frame, its cap (valence-3 corners) in view.
  const Scene scene = serpentAlone({1.9f, 2.3f, 1.6f}, {0.8f, 2.0f, -0.3f});
  for (const std::string tess : {"1", "3", "7", "16", "pixel"}) {
    Renderer renderer(scene, smoothFrame(tess));
    MetricsPass metrics(renderer);
    renderer.render(0.0);
    const PixelSamples samples = metrics.run(false);
    int covered = 0;
    for (std::size_t i = 0; i < samples.position.size(); ++i) covered += samples.isGeometry(i) ? 1 : 0;
    EXPECT_GT(covered, 5000) << "--tess " << tess;
    EXPECT_EQ(pinholes(samples), 0) << "--tess " << tess;
  }
}

// What the patches cover against rays from the camera into Embree's limit surface, pixel by pixel.
TEST(SmoothPatches, PixelTessellationCoversWhatTheLimitSurfaceCovers) {
  test::glContext();
  for (const glm::vec3 eye : {glm::vec3(1.9f, 2.3f, 1.6f), glm::vec3(5.0f, 2.0f, 4.0f)}) {
    const Scene scene = serpentAlone(eye, {0.6f, 1.6f, -0.3f});
    Renderer renderer(scene, smoothFrame("pixel"));
    MetricsPass metrics(renderer);
    RayScene rays(scene);
    renderer.render(0.0);
    rays.update(renderer.frame());
    const PixelSamples s = metrics.run(false);
    const glm::mat4 worldFromClip = glm::inverse(s.clipFromWorld);
    int either = 0, agree = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        // The pixel centre's ray (rows top first, clip y up).
        const glm::vec2 ndc((static_cast<float>(x) + 0.5f) / static_cast<float>(s.width) * 2.0f - 1.0f,
                            1.0f - (static_cast<float>(y) + 0.5f) / static_cast<float>(s.height) * 2.0f);
        const glm::vec4 near = worldFromClip * glm::vec4(ndc, 0.0f, 1.0f), far = worldFromClip * glm::vec4(ndc, 1.0f, 1.0f);
        const glm::vec3 origin = glm::vec3(near) / near.w;
        const bool traced = rays.firstHit(origin, glm::normalize(glm::vec3(far) / far.w - origin)) >= 0.0f;
        const bool drawn = s.isGeometry(s.index(x, y));
        if (!traced && !drawn) continue;
        ++either;
        agree += traced == drawn ? 1 : 0;
      }
    ASSERT_GT(either, 1000);
    EXPECT_GE(static_cast<double>(agree) / either, 0.99) << agree << " of " << either;
  }
}

// The triangles the tessellator made in one pass of a frame at t = 0.
std::uint64_t trianglesIn(const Scene& scene, const RenderSettings& settings, Pass pass) {
  Renderer renderer(scene, settings);
  renderer.setCountPatchTriangles(true);
  renderer.render(0.0);
  return renderer.patchTriangles()[static_cast<std::size_t>(pass)];
}

// Triangles per patch drawn (a pass culls the patches outside its target): against the same frame
// at one segment per edge, two triangles for each patch drawn.
double trianglesPerPatch(const Scene& scene, RenderSettings settings, Pass pass) {
  const auto triangles = static_cast<double>(trianglesIn(scene, settings, pass));
  settings.tessellation = *parseTessellation("1");
  const double patches = static_cast<double>(trianglesIn(scene, settings, pass)) / 2.0;
  return patches > 0.0 ? triangles / patches : 0.0;
}

TEST(SmoothPatches, PixelFactorsRiseWhereTheFitZoomsInAndFallWithDistance) {
  test::glContext();
  // The shadow pass: the scene fit spreads the map over the whole scene; the fit crops it to the
  // visible receivers (the close-up of the head's shadow), so each patch spans more texels (measured
  // 9.5 and 19.0 triangles per patch drawn).
  Scene scene = makeSmoothScene();
  scene.cameraPath = CameraPath({CameraKey{0.0, CameraPose{{-1.2f, 2.5f, 1.3f}, {0.9f, 2.4f, -1.45f}, glm::radians(35.0f)}}});
  scene.finalize();
  const double sceneFit = trianglesPerPatch(scene, smoothFrame("pixel"), Pass::Shadow);
  const double fitted = trianglesPerPatch(scene, smoothFrame("pixel", FitTechnique::VisiblePixels), Pass::Shadow);
  EXPECT_GT(sceneFit, 2.0);
  EXPECT_GT(fitted, 1.5 * sceneFit) << "triangles per patch: scene fit " << sceneFit << ", fitted " << fitted;
  // The camera pass: the serpent seen from 3 m and from 12 m; fixed factors do not care.
  const Scene nearView = serpentAlone({2.5f, 2.0f, 2.5f}, {0.6f, 1.4f, -0.3f});
  const Scene farView = serpentAlone({8.0f, 3.0f, 9.0f}, {0.6f, 1.4f, -0.3f});
  const double nearPixel = trianglesPerPatch(nearView, smoothFrame("pixel"), Pass::Shading);
  const double farPixel = trianglesPerPatch(farView, smoothFrame("pixel"), Pass::Shading);
  EXPECT_GT(nearPixel, 2.0 * farPixel) << "triangles per patch: near " << nearPixel << ", far " << farPixel;
  EXPECT_EQ(trianglesPerPatch(nearView, smoothFrame("8"), Pass::Shading), 128.0);
  EXPECT_EQ(trianglesPerPatch(farView, smoothFrame("8"), Pass::Shading), 128.0);
}

}  // namespace
}  // namespace shadowfit
