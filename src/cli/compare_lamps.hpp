// `shadowfit compare --techniques per-light@RES,atlas@SIDE`: the scene's lamps (--lights N, a
// file's lights) shadowed by each peer, measured against ray-traced truth per lamp and over all
// (pixel, lamp) pairs; writes metrics.json, report.html and each technique's frame and worst
// lamp's error map.
#pragma once

#include "cli/cli_common.hpp"

#include <optional>
#include <string>
#include <vector>

namespace shadowfit::cli {

struct LampTechnique {
  std::string name;  // as written
  LampShadowSettings settings;
};

// The entries of a technique list when every one is a lamp peer (per-light@RES, atlas@SIDE,
// none); nullopt when none is; throws std::invalid_argument when the list mixes both kinds or
// repeats an entry.
std::optional<std::vector<LampTechnique>> parseLampTechniqueList(const std::string& text);

// A technique entry's image folder: '@' and '/' become '-', so that it survives any file system.
std::string folderName(const std::string& name);

// Runs the measurement and writes the results into `out` (a fresh folder: cli/results_folder.hpp);
// `shownOut`: where they will be once moved into place, for the paths printed.
int runLampCompare(const SceneOptions& options, const std::vector<LampTechnique>& techniques, const std::string& out,
                   const std::string& shownOut);

}  // namespace shadowfit::cli
