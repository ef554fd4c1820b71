// Technique entries of every command, TECH@[Kx]RES[/FILTER][+FLAG...]: render's and view's
// --technique, compare's and bench's --techniques lists ("basic@2048,csm@4x1024,fit-shadowed@4x1024/pcf5"),
// the core's grammar (shadowfit::parseTechniqueEntry) with the testbed's caster passes as flags
// (+per-layer, +layered, +culled).
#pragma once

#include "render/technique_spec.hpp"

#include <shadowfit/light_fitter.hpp>

#include <string>
#include <vector>

namespace shadowfit::cli {

// The comma-separated entries of a list (--techniques, --lamp-techniques); throws
// std::invalid_argument naming the list when an entry is empty (a stray comma).
std::vector<std::string> listEntries(const std::string& list);
// One entry; throws std::invalid_argument with a one-line message naming it.
TechniqueSpec parseTechniqueSpec(const std::string& text);
// Comma-separated entries, none twice; throws std::invalid_argument naming the bad entry.
std::vector<TechniqueSpec> parseTechniqueList(const std::string& text);

// Throws CLI::ValidationError (a usage error) naming the entry when a spec cannot be served
// under the command's fitting settings `fit` (servingProblem: the core's rules) or its caster pass
// cannot cast for `light`; `option` names the entry's option (--technique, --techniques).
void checkLayersServable(const std::vector<TechniqueSpec>& specs, const LightFitSettings& fit, LightType light,
                         const char* option = "--techniques");

}  // namespace shadowfit::cli
