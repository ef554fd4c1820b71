// The technique lists of `compare` and `bench`: TECHNIQUE@[Kx]RES[/FILTER],... e.g.
// "basic@2048,csm@4x1024,fit-shadowed@4x1024/pcf5": K layers of RES^2 (K = 1 when left out), and
// "+OPTION"s for an entry's own caster pass or stabilisation (csm@4x1024+culled, fit-shadowed@2048+snap).
#pragma once

#include "render/technique_spec.hpp"

#include <shadowfit/light_fitter.hpp>

#include <string>
#include <vector>

namespace shadowfit::cli {

// Throws std::invalid_argument with a one-line message naming the bad entry.
std::vector<TechniqueSpec> parseTechniqueList(const std::string& text);

// Throws CLI::ValidationError (a usage error) naming the entry when a spec cannot be served
// under the command's fitting settings `fit` (servingProblem: the core's rules).
// ... or, with `casterPass` the command's --caster-pass, a spec's caster drawing.
void checkLayersServable(const std::vector<TechniqueSpec>& specs, const LightFitSettings& fit, LightType light,
                         CasterDrawing casterPass);

}  // namespace shadowfit::cli
