// The shadowfit command: parsing, dispatch, and the error conventions (usage errors exit 2 with
// one line; failures exit 1 with one line).
#include "cli/cli_common.hpp"
#include "cli/commands.hpp"
#include "cli/help_format.hpp"
#include "cli/memory_budget.hpp"
#include "cli/settings_file.hpp"
#include "util/log.hpp"

#include "gl/shader_library.hpp"
#include "report/image.hpp"

#include "gl/gl_context.hpp"
#include <shadowfit/version.hpp>

#include <map>

namespace shadowfit::cli {

namespace {

// The options that moved into the technique entry (after 0.4.0): what each became, for the refusal.
std::string movedOption(const std::string& option, const std::string& command) {
  const bool lists = command == "compare" || command == "bench";
  const std::string entry = lists ? "each --techniques entry" : "the --technique entry";
  static const std::map<std::string, std::string> kMoved = {
      {"--partitions", "the layer count K (TECH@KxRES, e.g. fit-shadowed@4x1024)"},
      {"--shadow-res", "the resolution RES (TECH@RES, e.g. basic@4096)"},
      {"--filter", "the filter (TECH@RES/FILTER, e.g. fit-shadowed@2048/pcf5)"},
      {"--warp", "the flag +warp (e.g. fit-shadowed@2048+warp)"},
      {"--stabilize", "the flag +snap or +nosnap (e.g. fit-shadowed@2048+nosnap)"},
      {"--caster-pass", "the flag +per-layer, +layered or +culled (e.g. csm@4x1024+culled)"}};
  if (option == "--shadow-res" && command == "bench") return {};  // bench's --table presets keep it
  if (const auto moved = kMoved.find(option); moved != kMoved.end())
    return option + " moved into " + entry + ": write " + moved->second + " (docs/reference/techniques.md)";
  if (option == "--lamp-shadows")
    return std::string("--lamp-shadows is now ") + (lists ? "--lamp-techniques (a list)" : "--lamp-technique") + ", in the same grammar";
  if (option == "--technique" && lists) return command + " takes a list: --techniques TECH@[Kx]RES[/FILTER][+FLAG...],...";
  if (option == "--techniques" && !lists) return command + " takes one technique: --technique TECH@[Kx]RES[/FILTER][+FLAG...]";
  return {};
}

// What CLI11 would misread: "--camera=" with nothing after it takes the next argument as its value;
// an option that moved into the technique entry would only be "not expected".
std::string argumentProblem(int argc, const char* const* argv) {
  const std::string command = argc > 1 ? argv[1] : "";
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.size() > 3 && a.rfind("--", 0) == 0 && a.back() == '=')
      return a + " gives an empty value (write " + a.substr(0, a.size() - 1) + " VALUE)";
    if (const std::string moved = movedOption(a.substr(0, a.find('=')), command); !moved.empty()) return moved;
  }
  return {};
}

// CLI11 reports a mistyped command only as "a subcommand is required": name it instead. With
// --settings FILE.json, expands the file's options into `arguments` (after the command name; the
// command line's win). The problem in one line, or empty.
std::string commandProblem(CLI::App& app, const std::map<std::string, CommandRunner>& runners, std::vector<std::string>& arguments) {
  if (arguments.empty() || arguments[0].empty() || arguments[0][0] == '-') return {};
  if (runners.count(arguments[0]) == 0) {
    std::string known;
    for (const auto& [name, runner] : runners) known += (known.empty() ? "" : ", ") + name;
    return "unknown command '" + arguments[0] + "' (commands: " + known + "; see 'shadowfit --help')";
  }
  try {
    // A moved option passes, to be refused by its new spelling (argumentProblem).
    arguments = expandSettingsFile(arguments, [command = app.get_subcommand(arguments[0]), &arguments](const std::string& name) {
      return command->get_option_no_throw("--" + name) != nullptr || !movedOption("--" + name, arguments[0]).empty();
    });
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return {};
}

}  // namespace

int runMain(int argc, const char* const* argv) {
  CLI::App app{"shadowfit: view-adaptive shadow mapping (Bhandare 2012) and its testbed", "shadowfit"};
  app.set_version_flag("--version", std::string("shadowfit ") + version());
  app.require_subcommand(1);
  app.formatter(groupedHelpFormatter());  // the commands inherit it
  std::map<std::string, CommandRunner> runners;
  runners["info"] = addInfoCommand(app);
  runners["render"] = addRenderCommand(app);
  runners["compare"] = addCompareCommand(app);
  runners["bench"] = addBenchCommand(app);
  runners["export"] = addExportCommand(app);
  runners["view"] = addViewCommand(app);
  for (CLI::App* command : app.get_subcommands({})) {
    command->add_flag_callback("--quiet", [] { log::setThreshold(log::Level::Error); },
                               "Print errors only: no warnings or notes (SHADOWFIT_LOG=info|debug shows more)");
    addSettingsOption(*command);
    groupOptions(*command);
  }

  std::vector<std::string> arguments(argv + 1, argv + argc);
  if (const std::string problem = commandProblem(app, runners, arguments); !problem.empty()) {
    printError(problem);
    return kExitUsage;
  }
  std::vector<const char*> expanded{argv[0]};
  for (const std::string& a : arguments) expanded.push_back(a.c_str());
  argc = static_cast<int>(expanded.size());
  argv = expanded.data();
  if (const std::string problem = argumentProblem(argc, argv); !problem.empty()) {
    printError(problem);
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string command = "shadowfit";
    for (const CLI::App* sub : app.get_subcommands()) command += " " + sub->get_name();
    // CLI11 words a repeated option as a count ("At Most 1 required but received 2").
    std::string message = e.what();
    if (const std::size_t at = message.find("At Most 1 required but received"); at != std::string::npos)
      message = message.substr(0, at) + "given more than once";
    printError(message + " (see '" + command + " --help')");
    return kExitUsage;
  }

  const std::string name = app.get_subcommands().front()->get_name();
  try {
    const int status = runners.at(name)();
    log::info(name + ": peak resident memory " + std::to_string(peakResidentBytes() >> 20) + " MiB");
    return status;
  } catch (const ContextError& e) {
    printError(e.what());
  } catch (const CommandError& e) {
    printError(e.what());
  } catch (const IoError& e) {
    printError(e.what());
  } catch (const gl::ShaderError& e) {
    printError(e.what());
  } catch (const std::exception& e) {
    printError(e.what());
  }
  return kExitFailure;
}

}  // namespace shadowfit::cli
