// The bindings of GpuBindings checked against the context, once for each user: the fitter's
// (LightFitter) and the lamps' (ShadowAtlas). Each throws std::invalid_argument naming the
// settings' field for a binding the context does not have, or that two of the library's own
// passes would share.
#pragma once

#include <shadowfit/light_fit_settings.hpp>

namespace shadowfit {

void checkFitBindings(const GpuBindings& bindings);   // "LightFitSettings::bindings: ..."
void checkLampBindings(const GpuBindings& bindings);  // "LampShadowSettings::bindings: ..."

}  // namespace shadowfit
