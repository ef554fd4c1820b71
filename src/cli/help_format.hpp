// `--help` in groups: each option of every command put in its group by name (scene and light,
// techniques, measuring, output), the groups printed in that order, the research switches (the
// thesis tables' variants: --control, --reduce, --keep-*, --outside, --light-depth,
// --opaque-casters) last.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>

namespace shadowfit::cli {

// The formatter to set on the app before its commands are added (they inherit it).
std::shared_ptr<CLI::Formatter> groupedHelpFormatter();
// Puts each option of `command` in its group; call once its options are all added.
void groupOptions(CLI::App& command);

}  // namespace shadowfit::cli
