// The scenes built into the testbed, by name.
#pragma once

#include "scene/scene.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadowfit {

struct BuiltinSceneOptions {
  // Copies of the default scene's architecture block, laid out on a grid around the first; the
  // knob that scales the triangle count (~50k for 1, ~1M for 22).
  int copies = 1;
  // Lamps (Scene::lights) of the default scene, 0..kMaxDefaultSceneLamps (scene/scene_lights.hpp).
  int lamps = 0;
  // A cut-out caster on the default scene's plaza: a lattice screen (an alpha-tested quad, glTF's
  // MASK) whose square holes the low sun throws across the walker's circle.
  bool cutout = false;
};

// Thesis stand-in for Elephants Dream: a tiled plaza with a colonnade, an arch and a railing (long
// thin shadows under a low sun), and a walking articulated character that the camera path closes
// in on (where a scene-wide shadow map aliases badly) before pulling back to a wide view.
Scene makeDefaultScene(const BuiltinSceneOptions& options = {});

// A 1 m cube floating 1 m above a 10 m plane, the sun straight overhead, the camera looking down
// at it: the shadow under the cube is known exactly from geometry.
Scene makeBoxOverPlaneScene();

// A smooth caster and a magnified shadow (issue 16): a serpent (a Catmull-Clark subdivision
// surface, skinned at its control points) rearing up in front of a wall, the sun and a close spot
// throwing its outline onto the wall, the camera closing in on the shadow of its head.
Scene makeSmoothScene();

// Indoors (issue 43): an enclosed two-storey arcade around a courtyard open to the sky (10 x 30 m,
// galleries 4 m deep), a long axis for deep views, cloth banners hung in the arches, alpha-tested
// ivy and potted plants, sixteen lamps (sconces close to the walls, spots through the arches) and
// the walker crossing the courtyard; the sun high, the camera from a view down the east arcade to
// the upper gallery. Nearly every visible pixel receives shadow.
Scene makeAtriumScene();

std::vector<std::string> builtinSceneNames();
std::optional<Scene> makeBuiltinScene(std::string_view name, const BuiltinSceneOptions& options = {});

}  // namespace shadowfit
