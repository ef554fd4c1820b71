// `compare --suite`: one fixed set of views that every layout threshold and rule is checked on,
// so that a change is measured beyond one path: the default path under the sun, the walker
// close-up, the box scene, the smooth serpent, the point light, the spot, and the atrium's deep
// view and upper gallery. Each view is a
// compare run of its own (scene, light, camera, frames); the suite prints one table per view and
// a summary, and writes suite.json beside the views' folders.
#pragma once

#include "cli/cli_common.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shadowfit::cli {

struct SuiteView {
  std::string name;   // its folder under --out, e.g. "path"
  std::string about;  // one line for the tables
  std::string scene, light;
  double time = 0.0, fps = 1.0;
  int frames = 1;
  std::optional<std::pair<glm::dvec3, glm::dvec3>> camera;  // a fixed camera (eye, target), else the scene's path
};

// The suite's views, in the order they run.
const std::vector<SuiteView>& suiteViews();

// `options` set to `view`: its scene, light, camera and frames (`framesCap` > 0: at most that
// many, for quick runs), the rest (size, fitting options, techniques) as given; a view on another
// scene than the default drops the default scene's own --lights, --copies and --cutout.
SceneOptions sceneOptionsFor(const SceneOptions& options, const SuiteView& view, int framesCap);

// The options a suite fixes per view, and so refuses on its command line.
inline constexpr const char* kSuiteFixedOptions[] = {"--scene", "--light", "--camera", "--time", "--fps", "--lights"};

}  // namespace shadowfit::cli
