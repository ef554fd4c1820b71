// How the shadow pass draws the casters into a set of K layers (both stay GPU-resident; see
// docs/design/sets.md, "Casters per layer" for what each costs), and the names the CLI, the viewer and bench
// JSON give them.
#pragma once

#include <shadowfit/light.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadowfit {

enum class CasterDrawing {
  PerLayer,  // K passes, each every caster into one layer (its crop clips the rest)
  Layered,   // one pass: every caster drawn K times, gl_Layer from the vertex stage
  Culled,    // K passes, each drawing only the static instances a GPU cull pass kept for it
};

// "per-layer", "layered", "culled" (the "+PASS" flag of a technique entry).
const char* toString(CasterDrawing pass);
std::optional<CasterDrawing> parseCasterPass(std::string_view name);
std::vector<std::string> casterPassNames();
// Why `drawing` cannot cast for `light` (a point light's faces are not culled), or empty: the
// renderer refuses it, and the command line says it first as a usage error.
std::string casterDrawingProblem(LightType light, CasterDrawing drawing);

}  // namespace shadowfit
