// The scene's many lights (Scene::lights): the default scene's lamps, placed deterministically,
// and the one check every source of lights (--lights, scene JSON, glTF KHR_lights_punctual) applies.
#pragma once

#include <shadowfit/light.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadowfit {

inline constexpr int kMaxDefaultSceneLamps = 64;
inline constexpr std::size_t kMaxSceneLights = 256;

// The default scene's first `count` lamps (0..kMaxDefaultSceneLamps): posts on a 5 m grid over
// the plaza (one row along the colonnade), nearest the plaza's centre first, 2.6 or 3.4 m up; every
// third a spot aimed down (cone 25..35 degrees, range 9 m), the others points (range 7 m), in
// warm tints. Deterministic: lamp k is the same for every count above k.
std::vector<Light> defaultSceneLamps(int count);

// KHR_lights_punctual's name of a light type ("directional" for the sun, "spot", "point"), and
// the type of a name (nullopt for any other), as glTF files and scene JSON write them.
const char* punctualTypeName(LightType type);
std::optional<LightType> punctualType(std::string_view name);

// What is wrong with `light` as a scene light ("range must be a finite number >= 0, got -1"),
// or empty: finite position and colour, unit direction, intensity and range >= 0, and for a spot
// 0 <= inner < outer <= 90 degrees.
std::string sceneLightProblem(const Light& light);

}  // namespace shadowfit
