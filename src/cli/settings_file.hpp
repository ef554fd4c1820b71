// `--settings FILE.json` on every command: a study as a file. The file is one JSON object whose
// keys are the command's own option names without the dashes ("technique", "size", "lights",
// "lamp-technique", ...) and whose values are what the option takes: a string or a number, true for
// a flag (false leaves it off), an array for a list (joined with commas, as --techniques takes
// it). Options on the command line win over the file's; a key the command does not have is
// refused by name.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace shadowfit::cli {

// Adds --settings to `command`'s options (for its --help; expandSettingsFile reads the file).
void addSettingsOption(CLI::App& command);

// The arguments (argv[1..]: the command, then its options) with the file of a "--settings FILE"
// (or "--settings=FILE") among them expanded in after the command name, but for the options the
// command line gives itself; `hasOption(name)` says whether the command has --name. Throws
// std::invalid_argument naming the file and the problem.
std::vector<std::string> expandSettingsFile(const std::vector<std::string>& arguments,
                                            const std::function<bool(const std::string&)>& hasOption);

}  // namespace shadowfit::cli
