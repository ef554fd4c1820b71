// fit-shadowed's CoarsePass::Auto (src/shadow/coarse_skip.hpp): indoors, where its keep test keeps
// nearly every visible pixel, S' is left out, the reduction keeps what fit-visible keeps, and S' is
// drawn one frame in eight to measure the share again; on the plaza it is never left out.
#include "render/renderer.hpp"
#include "scene/builtin_scenes.hpp"
#include "test_support.hpp"

#include <shadowfit/light_fitter_probe.hpp>

#include <gtest/gtest.h>

#include <epoxy/gl.h>

namespace shadowfit {
namespace {

std::uint32_t keptPixels(const LightFitter& fitter) {
  std::uint32_t kept = 0;
  for (const LightLayer& layer : probe::readLayers(fitter)) kept += layer.bounds.count;
  return kept;
}

// Whether each of `frames` frames a tenth of a second apart from t = 0 left S' out (the frame
// waits for the GPU, so each frame reads the share the one before it measured).
std::vector<bool> skippedFrames(const Scene& scene, int frames, std::vector<std::uint32_t>* kept = nullptr) {
  RenderSettings s = test::smallFrame(FitTechnique::ShadowedPixels, 320, 180, 1024);
  s.fit.research.coarsePass = CoarsePass::Auto;
  Renderer renderer(scene, s);
  std::vector<bool> skipped;
  for (int f = 0; f < frames; ++f) {
    renderer.render(0.1 * f);
    glFinish();
    if (kept) kept->push_back(keptPixels(renderer.fitter()));
    skipped.push_back(renderer.fitter().casterPasses(CasterStage::Coarse).empty());
  }
  return skipped;
}

TEST(CoarseSkip, IndoorsSPrimeIsLeftOutAndProbedEveryEighthFrame) {
  test::glContext();
  const Scene atrium = makeAtriumScene();
  std::vector<std::uint32_t> kept;
  const std::vector<bool> skipped = skippedFrames(atrium, 10, &kept);
  // Frame 0 measures about 91% kept (the deep view); 1..7 leave S' out; 8 probes; 9 reads the probe's.
  EXPECT_EQ(skipped, (std::vector<bool>{false, true, true, true, true, true, true, true, false, true}));
  // A frame without S' keeps what fit-visible keeps: every visible pixel the light reaches.
  RenderSettings visible = test::smallFrame(FitTechnique::VisiblePixels, 320, 180, 1024);
  Renderer reference(atrium, visible);
  reference.render(0.1);
  EXPECT_EQ(kept[1], keptPixels(reference.fitter()));
  EXPECT_LT(kept[0], kept[1]) << "the frame with S' keeps fewer";
  EXPECT_GT(static_cast<double>(kept[0]) / kept[1], 0.85) << "...but not many fewer";
}

TEST(CoarseSkip, OnThePlazaSPrimeIsNeverLeftOut) {
  test::glContext();
  for (const bool skipped : skippedFrames(makeDefaultScene(), 4)) EXPECT_FALSE(skipped);
}

}  // namespace
}  // namespace shadowfit
