// One entry of the technique lists of `compare` and `bench`, TECHNIQUE@[Kx]RES[/FILTER][+OPTION...]
// with OPTION a caster pass or a stabilisation (e.g. "fit-shadowed@4x1024/pcf5+culled+snap"), parsed once (cli/technique_list.cpp) into typed values
// that the renderer settings, the reports and the JSON read. GL-free.
#pragma once

#include "render/caster_pass.hpp"

#include <shadowfit/light_fitter.hpp>
#include <shadowfit/names.hpp>

#include <optional>
#include <string>

namespace shadowfit {

struct TechniqueSpec {
  std::string name;  // as given (or text() for generated entries): names the images and rows
  FitTechnique technique = FitTechnique::SceneBounds;
  int shadowResolution = 2048;          // per layer
  int partitions = 1;                   // layers of the set (K), a point light's per cube face
  int faces = 1;                        // the light's: a point light's six cube faces, each of K layers
  ShadowFilter filter;
  std::optional<CasterDrawing> casterPass;  // "+PASS" of the entry; nullopt: the command's --caster-pass
  std::optional<Stabilize> stabilize;    // "+snap" / "+off"; nullopt: the command's --stabilize
  bool warp = false;                     // "+warp": the fit inside LiSPSM's warp (else the command's --warp)

  // Layers of the set: K, six faces of K for a point light.
  int layers() const { return faces * partitions; }
  // The texels the set holds: layers x RES^2 (what equal-memory comparisons hold equal).
  long long texelBudget() const { return static_cast<long long>(layers()) * shadowResolution * shadowResolution; }
  // The entry in its canonical spelling (K and the filter only when not 1 / point).
  std::string text() const {
    return std::string(toString(technique)) + "@" + (partitions > 1 ? std::to_string(partitions) + "x" : "") +
           std::to_string(shadowResolution) + (filter.kind == ShadowFilter::Kind::Point ? "" : "/" + filter.name()) +
           (casterPass ? std::string("+") + toString(*casterPass) : "") +
           (stabilize ? std::string("+") + toString(*stabilize) : "") + (warp ? "+warp" : "");
  }
};

}  // namespace shadowfit
