// The subcommands of the shadowfit command. Each registers its options on the app and returns a
// runner that does the work after parsing and returns the exit code.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace shadowfit::cli {

using CommandRunner = std::function<int()>;

CommandRunner addInfoCommand(CLI::App& app);
CommandRunner addRenderCommand(CLI::App& app);
CommandRunner addCompareCommand(CLI::App& app);
CommandRunner addBenchCommand(CLI::App& app);
CommandRunner addExportCommand(CLI::App& app);
CommandRunner addViewCommand(CLI::App& app);

// Parses argv and runs the chosen subcommand; the whole command line tool. Returns the exit code.
int runMain(int argc, const char* const* argv);

}  // namespace shadowfit::cli
