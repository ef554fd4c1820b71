// The testbed's door into a ShadowAtlas (its metrics, displays and bench's cache state read the
// layout, the views and the counters): the LampShadows that runs the atlas's frames. Not
// installed; an engine has shadowfit/shadow_atlas_probe.hpp.
#pragma once

#include "lamps/lamp_shadows.hpp"

#include <shadowfit/shadow_atlas.hpp>

namespace shadowfit {

// Made now, over the first lamps by id, when no frame has run yet.
LampShadows& lampShadowsOf(ShadowAtlas& atlas);
// Null before the first frame (or lampShadowsOf(ShadowAtlas&)).
const LampShadows* lampShadowsOf(const ShadowAtlas& atlas);

}  // namespace shadowfit
