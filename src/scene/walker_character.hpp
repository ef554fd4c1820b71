// An articulated walking figure (15 joints, linear-blend skinned, weights blended at the joints),
// the default scene's stand-in for the thesis' animated film characters.
#pragma once

#include "scene/scene.hpp"

namespace shadowfit {

// `path(t)` places the figure (its feet at y = 0 of the returned frame, facing its +z); the walk
// cycle's phase follows the distance walked so the feet do not slide.
Character makeWalkerCharacter(std::function<glm::mat4(double t)> path, double metersPerSecond);

}  // namespace shadowfit
