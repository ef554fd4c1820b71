// `shadowfit compare --lamp-techniques per-light@RES,atlas@SIDE`: the scene's lamps (--lights N, a
// file's lights) shadowed by each peer, measured against ray-traced truth per lamp and over all
// (pixel, lamp) pairs; writes metrics.json, report.html and each technique's frame and worst
// lamp's error map.
#pragma once

#include "cli/cli_common.hpp"
#include "report/lamp_report.hpp"

#include <optional>
#include <string>
#include <vector>

namespace shadowfit::cli {

struct LampTechnique {
  std::string name;  // as written
  LampShadowSettings settings;
};

// The entries of --lamp-techniques (per-light@RES, atlas@SIDE, fit-atlas@SIDE, none, each
// [/FILTER][+FLAG...]); throws std::invalid_argument naming an entry that is none of them, is
// empty or repeats another.
std::vector<LampTechnique> parseLampTechniqueList(const std::string& text);

// Adds --lamp-techniques LIST (compare, bench): the lamps' techniques, filling `specs`.
void addLampTechniquesOption(CLI::App& command, std::vector<LampTechnique>& specs);

// A technique entry's image folder: '@' and '/' become '-', so that it survives any file system.
std::string folderName(const std::string& name);

// Runs the measurement and writes the results into `out` (a fresh folder: cli/results_folder.hpp);
// `shownOut`: where they will be once moved into place, for the paths printed; `kept`: where the
// results go (the frame's table of compare with both lists).
int runLampCompare(const SceneOptions& options, const std::vector<LampTechnique>& techniques, const std::string& out,
                   const std::string& shownOut, LampCompareResults* kept = nullptr);

}  // namespace shadowfit::cli
