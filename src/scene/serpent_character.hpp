// A smooth animated creature: a serpent whose body lies along the ground and rears up into a head,
// swaying on a travelling wave. Its surface is a Catmull-Clark control cage (rings of eight control
// points along an 11-joint spine, each end closed by a 2 x 2 grid of quads whose four corners on
// the last ring are extraordinary vertices of valence 3), skinned at the control points.
#pragma once

#include "scene/scene.hpp"

namespace shadowfit {

// Placed by worldFromModel: the body along model +z on y = 0, rearing up along +y, the head
// looking along +z about 2.6 m up.
Character makeSerpentCharacter(const glm::mat4& worldFromModel);

}  // namespace shadowfit
