// Options given on the command line that the chosen scene, light or techniques do not use: each
// named once on stderr ("--keep-test sets fit-shadowed's keep test; basic@2048 ignores it"), so that
// a run that silently measured something else than its user meant says so. GL-free.
#pragma once

#include "cli/cli_common.hpp"
#include "render/technique_spec.hpp"
#include "scene/scene.hpp"

#include <string>
#include <vector>

namespace shadowfit::cli {

// The lines for `options.given` against the scene and the techniques the command runs.
std::vector<std::string> ignoredOptionNotes(const SceneOptions& options, const Scene& scene,
                                            const std::vector<TechniqueSpec>& techniques);
// The same as warnings, each line once per process (bench makes its scene once per configuration).
void warnIgnoredOptions(const SceneOptions& options, const Scene& scene, const std::vector<TechniqueSpec>& techniques);
// One warning, once per process.
void warnOnce(const std::string& line);

}  // namespace shadowfit::cli
