// What the subcommands share: exit codes, the render options (scene, light, size, time range,
// output) and their validation, and the one-line error convention.
#pragma once

#include "render/renderer.hpp"
#include "scene/builtin_scenes.hpp"

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

namespace shadowfit::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the command could not do its job (no GL context, unwritable output)
constexpr int kExitUsage = 2;    // bad command line

// Thrown by a command for a failure that should end it with one line and exit code 1.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RenderOptions {
  std::string scene = "default";
  std::string light = "sun";
  int width = 1280;
  int height = 720;
  int shadowResolution = 2048;
  int frames = 1;
  double fps = 30.0;
  double time = 0.0;
  int copies = 1;
  bool inset = false;
  std::string out = "out/render";

  // The frame times: `frames` frames from `time`, 1/fps apart.
  std::vector<double> frameTimes() const;
  RenderSettings renderSettings() const;
  Scene makeScene() const;
};

// Adds --scene, --light, --size, --shadow-res, --frames, --fps, --time, --copies, --inset, --out.
void addRenderOptions(CLI::App& command, RenderOptions& options);

// Creates `folder` if needed and checks that a file can be written in it; throws CommandError.
void requireWritableFolder(const std::string& folder);

// "shadowfit: error: MESSAGE" on stderr.
void printError(const std::string& message);

}  // namespace shadowfit::cli
