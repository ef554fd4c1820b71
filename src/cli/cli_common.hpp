// What the subcommands share: exit codes, the render options (scene, light, size, time range,
// output) and their validation, and the one-line error convention.
#pragma once

#include "render/renderer.hpp"
#include "render/technique_spec.hpp"
#include "scene/builtin_scenes.hpp"
#include "lamps/lamp_layout.hpp"
#include "scene/scene_lights.hpp"

#include <CLI/CLI.hpp>

#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadowfit::cli {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the command could not do its job (no GL context, unwritable output)
constexpr int kExitUsage = 2;    // bad command line
constexpr int kExitTooFewReceivers = 3;  // compare: written, but the metrics rest on too few receivers

// Thrown by a command for a failure that should end it with one line and exit code 1.
class CommandError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What to render: the scene, light, image size and the stretch of animation. Shared by render and
// compare (and later bench).
struct SceneOptions {
  std::string scene = "default";
  std::string light = "sun";
  int width = 1280;
  int height = 720;
  int frames = 1;
  double fps = 30.0;
  double time = 0.0;
  int copies = 1;
  int lamps = 0;  // --lights N: the default scene's lamps
  bool cutout = false;  // --cutout: the default scene's lattice screen
  LampShadowSettings lampShadows;  // --lamp-technique (compare, bench: the first of --lamp-techniques)
  // Loaded scenes (.gltf, .glb, .json): --animation NAME|INDEX|none and --ground on|off.
  std::string animation;
  std::optional<bool> ground;
  bool allowOutsidePaths = false;  // scene files' paths may leave their folder
  // --camera EX,EY,EZ:TX,TY,TZ replaces the camera path by a fixed camera: eye and target in the
  // scene's own coordinates (as --light-pos), moved with the scene where it is re-based.
  std::optional<std::pair<glm::dvec3, glm::dvec3>> camera;
  // --light-dir X,Y,Z replaces the sun's direction (the direction the light travels).
  std::optional<glm::vec3> sunDirection;
  // --light-pos X,Y,Z replaces the point light's position (in the scene's own coordinates).
  std::optional<glm::dvec3> pointPosition;
  // --light-size S sets the light's size (Light::size): the sun's angular diameter in degrees,
  // a spot's or point's radius in metres.
  std::optional<double> lightSize;
  // The fitting options, the bias and the layer blend (technique, layers, resolution and filter
  // are set per command or per technique entry).
  LightFitSettings fit;
  bool opaqueCasters = false;  // --opaque-casters
  Tessellation tessellation;  // smooth characters: --tess flat|N|pixel
  // The fitting and tessellation options written on the command line (e.g. "--keep-test"), so that
  // those the scene, light or techniques do not use can be named (cli/option_use.hpp).
  std::set<std::string> given;

  // The frame times: `frames` frames from `time`, 1/fps apart.
  std::vector<double> frameTimes() const;
  LightType lightType() const { return *fromString<LightType>(light); }
  // RenderSettings with this size, light and fitting options, for a set of `partitions` layers.
  RenderSettings renderSettings(int shadowResolution, FitTechnique technique, const ShadowFilter& filter = ShadowFilter{},
                                int partitions = 1) const;
  // ... for one technique entry (its flags and caster pass included).
  RenderSettings renderSettings(const TechniqueSpec& spec) const;
  // The built-in scene or the scene file, with --camera and --light-dir applied; a bad file throws
  // CommandError naming it. A loaded file's notes (unsupported features) go to stderr once.
  Scene makeScene() const;
};

// Adds --scene, --light, --size, --frames, --fps, --time, --copies, --animation, --ground,
// --camera, --light-dir and the
// fitting options --control, --reduce, --depth-range, --light-depth, --outside, --split-lambda, and the bias
// --bias-constant, --bias-slope, --normal-offset.
void addSceneOptions(CLI::App& command, SceneOptions& options);
// The core's rule (shadowfit::findProblem, the one the fitter's constructor applies) for
// `technique` with `partitions` layers of `light` under the command's fitting settings `fit`:
// the option to change and why, or nullopt when it can be served.
struct OptionProblem {
  std::string option;  // e.g. "--technique", "--reduce"
  std::string message;
};
// Refuses an empty path ("") with a message naming the option.
CLI::Validator nonEmptyPath();
// The command's fitting settings `fit` for one technique entry: `technique` with `partitions` (a
// point light's per cube face) under `light`.
LightFitSettings entrySettings(LightFitSettings fit, FitTechnique technique, int partitions, LightType light);
// Why `fit` cannot serve `technique` with `partitions` (a point light's per cube face) under `light`.
std::optional<OptionProblem> servingProblem(LightFitSettings fit, FitTechnique technique, int partitions, LightType light);
// Adds --technique ENTRY (TECH@[Kx]RES[/FILTER][+FLAG...], cli/technique_list.hpp), starting at
// `initial` and checked with the scene options' fitting settings when the command line is parsed.
void addTechniqueOption(CLI::App& command, TechniqueSpec& spec, SceneOptions& options, const std::string& initial);
// Adds --lamp-technique RULE@SIDE[/FILTER][+FLAG...] (render, view): the lamps' technique.
void addLampTechniqueOption(CLI::App& command, SceneOptions& options);
// Adds --out with the given default.
void addOutOption(CLI::App& command, std::string& out);
// Adds --shadow-res (a power of two in 64..16384): bench's --table presets.
CLI::Option* addShadowResOption(CLI::App& command, int& resolution);
// "must be a power of two in 64..16384, got N", or empty when `text` is one.
std::string checkShadowResolution(const std::string& text);

// Range checks that CLI::Range lacks: a floating-point option's value must be a finite number
// (NaN passes CLI::Range) in [lo, hi]; an integer option's a whole number ("expected an integer,
// got '2.5'") in [lo, hi]. Both name the value in their message.
CLI::Validator finiteRange(double lo, double hi);
CLI::Validator integerRange(long long lo, long long hi);

// A progress bar on stderr, drawn only when stderr is a terminal.
class Progress {
 public:
  explicit Progress(int total);
  void update(int done) const;

 private:
  int total_;
  bool enabled_;
};

// Creates `folder` if needed and checks that a file can be written in it; throws CommandError.
void requireWritableFolder(const std::string& folder);
// The same for a file to be written at the end of a long run: its folder (created if needed)
// takes a file, and `path` is not a folder or a device; throws CommandError.
void requireWritableFile(const std::string& path);

// "shadowfit: error: MESSAGE" on stderr, MESSAGE as printableMessage() makes it.
void printError(const std::string& message);
// One printable line: quoted tokens longer than kMaxQuotedToken characters shortened in the
// middle ("..."), control bytes written as \xNN.
inline constexpr std::size_t kMaxQuotedToken = 80;
std::string printableMessage(const std::string& message);

}  // namespace shadowfit::cli
