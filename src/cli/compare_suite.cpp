#include "cli/compare_suite.hpp"

#include <algorithm>

namespace shadowfit::cli {

const std::vector<SuiteView>& suiteViews() {
  // The default path 20 s at one frame a second (wide view, the walker's close-up, wide again);
  // the walker held in a fixed close view for a third of a second at 30 fps (edges crawling under
  // a moving caster); the box on its plane; the serpent at t = 2..8 s (the last its head's shadow
  // on the wall); the default path under the point light and the spot; and indoors, the atrium's
  // deep view down its east arcade and its upper gallery (where nearly every pixel receives shadow).
  static const std::vector<SuiteView> views = {
      {"path", "default path, sun", "default", "sun", 0.0, 1.0, 20, std::nullopt},
      {"walker", "walker close-up, sun, 30 fps", "default", "sun", 10.0, 30.0, 10,
       std::pair{glm::dvec3(-2.0, 2.5, 7.0), glm::dvec3(-2.0, 0.0, 1.0)}},
      {"box", "box over a plane, sun", "box", "sun", 0.0, 1.0, 2, std::nullopt},
      {"smooth", "smooth serpent, sun", "smooth", "sun", 2.0, 0.5, 4, std::nullopt},
      {"point", "default path, point light", "default", "point", 0.0, 1.0, 20, std::nullopt},
      {"spot", "default path, spot", "default", "spot", 0.0, 1.0, 20, std::nullopt},
      {"atrium-deep", "atrium, deep view down the east arcade, sun", "atrium", "sun", 0.0, 1.0, 4, std::nullopt},
      {"atrium-gallery", "atrium, the upper gallery over the courtyard, sun, 16 lamps lit", "atrium", "sun", 14.0, 1.0, 4,
       std::nullopt},
  };
  return views;
}

SceneOptions sceneOptionsFor(const SceneOptions& options, const SuiteView& view, int framesCap) {
  SceneOptions o = options;
  o.scene = view.scene;
  o.light = view.light;
  o.time = view.time;
  o.fps = view.fps;
  o.frames = framesCap > 0 ? std::min(view.frames, framesCap) : view.frames;
  o.camera = view.camera;
  if (view.scene != "default") {  // the default scene's own options (SceneOptions::makeScene refuses them elsewhere)
    o.lamps = 0;
    o.copies = 1;
    o.cutout = false;
  }
  return o;
}

}  // namespace shadowfit::cli
