// One technique entry of every command, TECH@[Kx]RES[/FILTER][+FLAG...] (the core's TechniqueEntry)
// with the testbed's caster passes as flags (e.g. "fit-shadowed@4x1024/pcf5+culled"), parsed once
// (cli/technique_list.cpp) into typed values that the renderer settings, the reports and the JSON
// read. GL-free.
#pragma once

#include "render/caster_pass.hpp"

#include <shadowfit/light_fitter.hpp>
#include <shadowfit/names.hpp>

#include <optional>
#include <string>

namespace shadowfit {

struct TechniqueSpec : TechniqueEntry {
  std::string name;  // as given (or text() for generated entries): names the images and rows
  int faces = 1;     // the light's: a point light's six cube faces, each of K layers
  std::optional<CasterDrawing> casterPass;  // "+PASS" of the entry; nullopt: per-layer

  // Layers of the set: K, six faces of K for a point light.
  int layers() const { return faces * partitions; }
  // The texels the set holds: layers x RES^2 (what equal-memory comparisons hold equal).
  long long texelBudget() const { return static_cast<long long>(layers()) * shadowResolution * shadowResolution; }
  // The entry in its canonical spelling (TechniqueEntry::text, the caster pass its caller flag).
  std::string text() const {
    TechniqueEntry entry = *this;
    entry.callerFlags.clear();
    if (casterPass) entry.callerFlags.emplace_back(toString(*casterPass));
    return entry.text();
  }
};

}  // namespace shadowfit
