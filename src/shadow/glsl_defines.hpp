// The #define lines the library's GLSL reads, from the settings: the bindings (every one, the
// defaults included, so that what a program was built with is visible in its source), the keep
// test's, and all the lookup's (LightFitter::glslDefines()).
#pragma once

#include <shadowfit/light_fit_settings.hpp>

#include <string>

namespace shadowfit {

std::string bindingDefines(const GpuBindings& bindings);
// SHADOWFIT_FIT_SHADOWED and SHADOWFIT_KEEP_MIN_MAP as the keep test uses them.
std::string keepTestDefines(const LightFitSettings& settings);
// The filter, linear depth, the keep test, the S' fallback and the bindings.
std::string lookupDefines(const LightFitSettings& settings);
// Whether the keep test reads a one-fetch map (S''s 3 x 3 minimum, or fit-counted's spread grid).
bool usesKeepMinMap(const LightFitSettings& settings);
// Whether the keep test keeps an area light's penumbra (fit-shadowed with the pcss filter).
bool keepsPenumbra(const LightFitSettings& settings);

}  // namespace shadowfit
