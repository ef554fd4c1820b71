#include "cli/cli_common.hpp"

#include "asset/asset_error.hpp"
#include "asset/scene_file.hpp"
#include "cli/option_use.hpp"
#include "cli/technique_list.hpp"
#include "util/atomic_file.hpp"
#include "util/log.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <utility>

#include <unistd.h>

namespace shadowfit::cli {
namespace {

constexpr int kMaxImageSide = 16384;

double parseFiniteDouble(const std::string& text) {
  std::size_t used = 0;
  const double v = std::stod(text, &used);
  if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument(text);
  return v;
}

float parseFiniteFloat(const std::string& text) {
  std::size_t used = 0;
  const float v = std::stof(text, &used);
  if (used != text.size() || !std::isfinite(v)) throw std::invalid_argument(text);
  return v;
}

// X,Y,Z of finite numbers (--light-dir, --light-pos); a usage error naming `option` otherwise.
glm::dvec3 parseTriple(const char* option, const std::string& value) {
  static const std::regex pattern(R"(([^,]+),([^,]+),([^,]+))");
  std::smatch m;
  glm::dvec3 v(0.0);
  try {
    if (!std::regex_match(value, m, pattern)) throw std::invalid_argument("pattern");
    for (int k = 0; k < 3; ++k) v[k] = parseFiniteFloat(m[k + 1]);
  } catch (const std::exception&) {
    throw CLI::ValidationError(option, "expected X,Y,Z, got '" + value + "'");
  }
  return v;
}

// "%g" of a range bound, for messages.
std::string bound(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", v);
  return text;
}

std::string joined(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

}  // namespace

std::vector<double> SceneOptions::frameTimes() const {
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) times.push_back(time + static_cast<double>(i) / fps);
  return times;
}

RenderSettings SceneOptions::renderSettings(int shadowResolution, FitTechnique technique, const ShadowFilter& filter,
                                            int partitions) const {
  RenderSettings s;
  s.width = width;
  s.height = height;
  s.fit = fit;
  s.fit.light = lightType();  // a point light's six faces of K follow from it (LightFitSettings::layerCount)
  s.fit.technique = technique;
  s.fit.partitions = partitions;
  s.fit.shadowResolution = shadowResolution;
  s.fit.filter = filter;
  s.opaqueCasters = opaqueCasters;
  s.tessellation = tessellation;
  s.lamps = lampShadows;
  return s;
}

RenderSettings SceneOptions::renderSettings(const TechniqueSpec& spec) const {
  RenderSettings s = renderSettings(spec.shadowResolution, spec.technique, spec.filter, spec.partitions);
  s.fit = spec.appliedTo(s.fit);
  if (spec.casterPass) s.casterPass = *spec.casterPass;
  return s;
}

LightFitSettings entrySettings(LightFitSettings fit, FitTechnique technique, int partitions, LightType light) {
  fit.technique = technique;
  fit.partitions = partitions;
  fit.light = light;
  return fit;
}

std::optional<OptionProblem> servingProblem(LightFitSettings fit, FitTechnique technique, int partitions, LightType light) {
  const std::optional<SettingsProblem> problem = findProblem(entrySettings(std::move(fit), technique, partitions, light));
  if (!problem) return std::nullopt;
  // The option that sets the field (a point light's rules are the light's).
  static const std::pair<const char*, const char*> kOptions[] = {
      {"light", "--light"},           {"research.source", "--control"},    {"research.reduction", "--reduce"},
      {"research.outside", "--outside"}, {"layerBlend", "--partition-blend"}, {"evsmBleed", "--evsm-bleed"},
      {"splitLambda", "--split-lambda"}, {"bias", "--bias-constant"}};
  std::string option = "--technique";  // the entry: technique, layers, resolution, filter, flags
  for (const auto& [field, name] : kOptions)
    if (problem->field == field) option = name;
  if (light == LightType::Point && option != "--technique") option = "--light";
  return OptionProblem{option, problem->message};
}

Scene SceneOptions::makeScene() const {
  // One rule for the default scene's own options, on a built-in scene or a file: refused elsewhere
  // (a suite passes them to its views on the default scene only: compare_suite.hpp).
  if (scene != "default") {
    const std::string other = isSceneFilePath(scene) ? scene + " (its lights and content come from the file)" : "'" + scene + "'";
    if (copies != 1) throw CommandError("--copies applies to the built-in default scene, not to " + other);
    if (lamps != 0) throw CommandError("--lights applies to the built-in default scene, not to " + other);
    if (cutout) throw CommandError("--cutout applies to the built-in default scene, not to " + other);
  }
  std::optional<Scene> built;
  if (isSceneFilePath(scene)) {
    try {
      LoadedSceneFile loaded = loadSceneFile(scene, SceneFileOptions{animation, ground, allowOutsidePaths});
      static std::set<std::string> printed;  // bench loads the scene once per configuration
      for (const std::string& note : loaded.notes)
        if (printed.insert(note).second) log::warn(note);
      for (const std::string& line : loaded.animations)
        if (printed.insert(line).second) log::info(line);
      built = std::move(loaded.scene);
    } catch (const AssetError& e) {
      throw CommandError(e.what());
    }
  } else {
    if (!animation.empty() || ground) throw CommandError("--animation and --ground apply to scene files only");
    BuiltinSceneOptions sceneOptions;
    sceneOptions.copies = copies;
    sceneOptions.lamps = lamps;
    sceneOptions.cutout = cutout;
    built = makeBuiltinScene(scene, sceneOptions);
    if (!built) throw CommandError("unknown scene '" + scene + "'");
  }
  if (camera) {  // in the scene's coordinates, as --light-pos: moved with the scene's re-basing
    CameraPose pose;
    pose.wsEye = glm::vec3(camera->first - built->worldOrigin);
    pose.wsTarget = glm::vec3(camera->second - built->worldOrigin);
    built->cameraPath = CameraPath({CameraKey{0.0, pose}});
  }
  if (sunDirection) built->sun.wsDirection = *sunDirection;
  if (pointPosition) built->point.wsPosition = glm::vec3(*pointPosition - built->worldOrigin);
  if (lightSize) {
    const LightType type = lightType();
    Light& sized = type == LightType::Sun ? built->sun : type == LightType::Spot ? built->spot : built->point;
    sized.size = static_cast<float>(type == LightType::Sun ? glm::radians(*lightSize) : *lightSize);
  }
  // Options this combination ignores, said once (bench makes the scene once per configuration).
  if (opaqueCasters && !built->hasCutouts())
    warnOnce("--opaque-casters draws cut-out casters opaque; '" + built->name + "' has none (--cutout on the default scene), so it changes nothing");
  const auto local = std::count_if(built->lights.begin(), built->lights.end(), [](const Light& l) { return l.type != LightType::Sun; });
  if (local > kMaxShadedLamps)
    warnOnce("'" + built->name + "' has " + std::to_string(local) + " spot and point lights; the first " + std::to_string(kMaxShadedLamps) +
             " are shaded and shadowed, the rest left out");
  if (sunDirection && lightType() != LightType::Sun)
    warnOnce(std::string("--light-dir sets the sun; the ") + toString(lightType()) + " light ignores it");
  if (pointPosition && lightType() != LightType::Point)
    warnOnce(std::string("--light-pos sets the point light; the ") + toString(lightType()) + " ignores it");
  return std::move(*built);
}

void addTechniqueOption(CLI::App& command, TechniqueSpec& spec, SceneOptions& options, const std::string& initial) {
  spec = parseTechniqueSpec(initial);
  command
      .add_option_function<std::string>(
          "--technique",
          [&spec](const std::string& v) {
            try {
              spec = parseTechniqueSpec(v);
            } catch (const std::invalid_argument& e) {
              throw CLI::ValidationError("--technique", e.what());
            }
          },
          "The light's technique, TECH@[Kx]RES[/FILTER][+FLAG...] (docs/reference/techniques.md): basic, fit-visible, "
          "fit-shadowed, csm, fit-counted or lispsm; K layers of RES^2; /point, /bilinear, /pcf3../pcf9, /gauss3../gauss9, "
          "/castano5, /castano7, /pcss, /evsm; +nosnap, +warp, +layered, +culled; e.g. fit-shadowed@4x1024/pcf5")
      ->type_name("ENTRY")
      ->default_str(initial);
  command.parse_complete_callback([&spec, &options]() { checkLayersServable({spec}, options.fit, options.lightType(), "--technique"); });
}

std::string checkShadowResolution(const std::string& text) {
  return parseShadowResolution(text) ? std::string() : "must be a power of two in 64..16384, got " + text;
}

CLI::Option* addShadowResOption(CLI::App& command, int& resolution) {
  return command.add_option("--shadow-res", resolution, "Shadow map size in texels per side: a power of two, 64..16384")
      ->check(CLI::Validator([](std::string& value) { return checkShadowResolution(value); }, "POW2"))
      ->capture_default_str();
}

CLI::Validator nonEmptyPath() {
  return CLI::Validator([](const std::string& value) { return value.empty() ? std::string("must name a path, not \"\"") : std::string(); },
                        "PATH");
}

void addOutOption(CLI::App& command, std::string& out) {
  command.add_option("--out", out, "Output folder")->check(nonEmptyPath())->capture_default_str();
}


Progress::Progress(int total) : total_(total), enabled_(isatty(STDERR_FILENO) == 1) {}

void Progress::update(int done) const {
  if (!enabled_) return;
  constexpr int kWidth = 40;
  const int filled = total_ > 0 ? done * kWidth / total_ : kWidth;
  std::fprintf(stderr, "\r[%.*s%*s] %d/%d", filled, "########################################", kWidth - filled, "", done,
               total_);
  if (done == total_) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

namespace {

// What is rendered: the scene, its animation and ground, the light.
void addSceneSourceOptions(CLI::App& command, SceneOptions& o) {
  const std::vector<std::string> builtins = builtinSceneNames();
  command
      .add_option("--scene", o.scene,
                  "Scene to render: " + joined(builtins, ", ") + ", or a FILE.gltf, FILE.glb, a Catmull-Clark cage FILE.obj or scene FILE.json")
      ->check(
          [builtins](const std::string& value) -> std::string {
            if (isSceneFilePath(value) || std::find(builtins.begin(), builtins.end(), value) != builtins.end()) return {};
            return "unknown scene '" + value + "': expected " + joined(builtins, ", ") + " or a .gltf, .glb, .obj or .json file";
          },
          "SCENE")
      ->capture_default_str();
  command.add_option("--animation", o.animation,
                     "Scene files: the animation to play, by name or index, or none (default: the first)");
  command
      .add_option_function<std::string>(
          "--ground", [&o](const std::string& v) { o.ground = v == "on"; },
          "Scene files: a ground plane under the models, on (default) or off")
      ->check(CLI::IsMember({"on", "off"}));
  command.add_flag("--allow-outside-paths", o.allowOutsidePaths,
                   "Scene files: let model, buffer and image paths leave the file's folder (absolute, or climbing "
                   "out with ..); refused by default");
  command.add_option("--light", o.light,
                     "Light that casts the shadow: sun (orthographic), spot (perspective) or point (six cube faces, "
                     "each of the entry's K layers)")
      ->check(CLI::IsMember({"sun", "spot", "point"}))
      ->capture_default_str();
}

// The frames: image size, how many and when, the camera and the light's placement.
void addFrameOptions(CLI::App& command, SceneOptions& o) {
  command
      .add_option_function<std::string>(
          "--size",
          [&o](const std::string& value) {
            static const std::regex pattern(R"((\d+)x(\d+))");
            std::smatch m;
            if (!std::regex_match(value, m, pattern))
              throw CLI::ValidationError("--size", "expected WIDTHxHEIGHT, e.g. 1280x720, got '" + value + "'");
            // More digits than any allowed side: too large, without overflowing stoi.
            auto side = [](const std::string& digits) { return digits.size() > 6 ? kMaxImageSide + 1 : std::stoi(digits); };
            const int w = side(m[1]), h = side(m[2]);
            if (w > kMaxImageSide || h > kMaxImageSide)
              throw CLI::ValidationError("--size", "too large: width and height must be 1.." + std::to_string(kMaxImageSide) +
                                                       ", got '" + value + "'");
            if (w < 1 || h < 1)
              throw CLI::ValidationError("--size", "width and height must be 1.." + std::to_string(kMaxImageSide) +
                                                       ", got '" + value + "'");
            o.width = w;
            o.height = h;
          },
          "Image size WIDTHxHEIGHT")
      ->default_str("1280x720");
  command.add_option("--frames", o.frames, "Number of frames to render")
      ->check(integerRange(1, 1000000))
      ->capture_default_str();
  command.add_option("--fps", o.fps, "Animation frames per second: frame i is at time T + i/F")
      ->check(finiteRange(1e-3, 1e4))
      ->capture_default_str();
  command.add_option("--time", o.time, "Time T of the first frame in seconds; alone it renders one frame at T")
      ->check(finiteRange(0.0, 1e7))
      ->capture_default_str();
  command
      .add_option_function<std::string>(
          "--camera",
          [&o](const std::string& value) {
            static const std::regex pattern(R"(([^,:]+),([^,:]+),([^,:]+):([^,:]+),([^,:]+),([^,:]+))");
            std::smatch m;
            glm::dvec3 eye(0.0), target(0.0);
            bool inRange = true;
            try {
              if (!std::regex_match(value, m, pattern)) throw std::invalid_argument("pattern");
              for (int k = 0; k < 3; ++k) {
                eye[k] = parseFiniteDouble(m[k + 1]);
                target[k] = parseFiniteDouble(m[k + 4]);
                inRange = inRange && std::abs(eye[k]) <= 1e6 && std::abs(target[k]) <= 1e6;
              }
            } catch (const std::exception&) {
              throw CLI::ValidationError("--camera", "expected EX,EY,EZ:TX,TY,TZ (eye and target), got '" + value + "'");
            }
            if (!inRange)
              throw CLI::ValidationError("--camera", "every coordinate must lie within +-1e6, got '" + value + "'");
            if (!(glm::length(target - eye) >= 1e-6))
              throw CLI::ValidationError("--camera", "eye and target must differ, got '" + value + "'");
            o.camera = std::pair{eye, target};
          },
          "Fixed camera instead of the scene's path: eye and target, EX,EY,EZ:TX,TY,TZ");
  command
      .add_option_function<std::string>(
          "--light-dir",
          [&o](const std::string& value) {
            // In double: a float's squared length overflows from about 1e19 and would normalise to 0.
            const glm::dvec3 wide = parseTriple("--light-dir", value);
            const double length = glm::length(wide);
            if (!(length >= 1e-6)) throw CLI::ValidationError("--light-dir", "the direction must not be zero");
            o.sunDirection = glm::vec3(wide / length);
          },
          "Direction the sun's light travels, X,Y,Z (e.g. 0,-1,0 straight down)");
  command
      .add_option_function<std::string>(
          "--light-pos",
          [&o](const std::string& value) {
            const glm::dvec3 p = parseTriple("--light-pos", value);
            if (!(glm::length(p) <= 1e6)) throw CLI::ValidationError("--light-pos", "must lie within 1e6 of the origin");
            o.pointPosition = p;
          },
          "Where the point light sits, X,Y,Z in the scene's coordinates (default: the scene's lamp)");
}

// The light's size for soft shadows (after --light, which CLI11 sets first: the sun's limit is its own).
void addLightSizeOption(CLI::App& command, SceneOptions& o) {
  command
      .add_option_function<std::string>(
          "--light-size",
          [&o](const std::string& value) {
            double size = -1.0;
            try {
              size = parseFiniteDouble(value);
            } catch (const std::exception&) {
              throw CLI::ValidationError("--light-size", "expected a number, got '" + value + "'");
            }
            if (!(size >= 0.0 && size <= 1e3))
              throw CLI::ValidationError("--light-size", "must lie in 0..1000, got '" + value + "'");
            // --light is defined first, so CLI11 has set it by now.
            if (o.light == "sun" && size > 20.0)
              throw CLI::ValidationError("--light-size", "the sun's angular diameter must lie in 0..20 degrees, got '" + value + "'");
            o.lightSize = size;
          },
          "The light's size for soft shadows (the pcss filter, and compare's area-light truth): the sun's angular "
          "diameter in degrees (0..20; the real sun's is 0.53), a spot's or point's radius in metres; 0 (default) "
          "is hard");
}

// An option whose values are the names of an enum's values (include/shadowfit/names.hpp); noted
// in `o.given` when written.
template <typename Enum>
void addChoice(CLI::App& command, SceneOptions& o, const char* name, const char* help, Enum& target) {
  command
      .add_option_function<std::string>(
          name,
          [&target, &o, name](const std::string& v) {
            target = *fromString<Enum>(v);
            o.given.insert(name);
          },
          help)
      ->check(CLI::IsMember(namesOf<Enum>()));
}

// How the fit reduces the view and splits it into layers.
void addFitOptions(CLI::App& command, SceneOptions& o) {
  auto choice = [&command, &o](const char* name, const char* help, auto& target) { addChoice(command, o, name, help, target); };
  auto noteGiven = [&o](const char* name) { return [&o, name](const std::string&) { o.given.insert(name); }; };
  choice("--control", "Reduction input: texture (the thesis' control texture) or depth (camera depth; default)",
         o.fit.research.source);
  choice("--reduce", "Bounding-box reduction: gpu (default), gpu-single-group (the thesis' one group) or cpu",
         o.fit.research.reduction);
  choice("--depth-range", "Light near/far: scene (default) or tight (kept pixels' z extent, casters pancaked)",
         o.fit.depthRange);
  choice("--light-depth", "Spot light depth: projective (default) or linear (the thesis' uniform depth)",
         o.fit.lightDepth);
  choice("--partition-layout",
         "How fit-visible / fit-shadowed split K > 1 layers: depth (view-depth partitions, SDSM), tiles (a grid "
         "of light-space tiles over the kept pixels), adaptive (tiles where the depth partitions overlap) or auto "
         "(default: adaptive for fit-shadowed, depth for fit-visible)",
         o.fit.research.layout);
  command.add_option("--split-lambda", o.fit.splitLambda,
                     "csm: the practical split's blend of logarithmic (1) and uniform (0) cascade splits")
      ->check(finiteRange(0.0, 1.0))
      ->each(noteGiven("--split-lambda"))
      ->capture_default_str();
  command.add_option("--partition-blend", o.fit.layerBlend,
                     "Blend band between layers, a fraction of a layer's half width (0 = off): near a layer's edge "
                     "the lookup mixes in the next finest layer")
      ->check(finiteRange(0.0, 1.0))
      ->each(noteGiven("--partition-blend"))
      ->capture_default_str();
  command.add_option("--evsm-bleed", o.fit.evsmBleed,
                     "evsm: the light-bleeding reduction, 0..0.95: the factor's bottom share cut to 0 (less light "
                     "leaks where casters overlap; penumbrae darken)")
      ->check(finiteRange(0.0, 0.95))
      ->each(noteGiven("--evsm-bleed"))
      ->capture_default_str();
}

// How the casters are drawn: the shadow pass over the layers, the smooth characters' tessellation.
void addCasterOptions(CLI::App& command, SceneOptions& o) {
  command
      .add_option_function<std::string>(
          "--tess",
          [&o](const std::string& v) {
            o.tessellation = *parseTessellation(v);
            o.given.insert("--tess");
          },
          "Smooth characters (Catmull-Clark cages, --scene smooth): pixel (default: each pass's factors keep the "
          "triangles within half a pixel of the patch, camera pixels or fitted shadow-map texels), pixel:T "
          "(within T pixels, 0.05..8), N (1..64 segments per patch edge) or flat (the control cage's own triangles)")
      ->check([](const std::string& v) {
        return parseTessellation(v) ? std::string() : "takes flat, pixel, pixel:T (T 0.05..8) or a whole number 1..64, not '" + v + "'";
      });
}

// What fit-shadowed keeps and looks up outside its map, how crops move between frames, the bias.
void addKeepAndLookupOptions(CLI::App& command, SceneOptions& o) {
  auto choice = [&command, &o](const char* name, const char* help, auto& target) { addChoice(command, o, name, help, target); };
  choice("--outside", "fit-shadowed lookups outside the fitted map: lit (default) or coarse (ask S')", o.fit.research.outside);
  choice("--keep-test",
         "fit-shadowed's keep test: min-map (default: one fetch of S''s 3x3 minimum, made once per frame at S' "
         "resolution) or nine (nine S' fetches per camera pixel); the same pixels with --keep-plane flat, about the same "
         "against the receiver's plane",
         o.fit.research.keepTest);
  choice("--keep-plane",
         "fit-shadowed's keep test compares S' against: receiver (default: the receiver's plane continued under "
         "each S' texel, one texel of tolerance) or flat (the receiver's depth, two texels: the thesis' test)",
         o.fit.research.keepPlane);
  command.add_option("--bias-constant", o.fit.bias.constantTexels, "Depth bias toward the light, in fitted texels")
      ->check(finiteRange(0.0, 100.0))
      ->capture_default_str();
  command.add_option("--bias-slope", o.fit.bias.slopeTexels, "Slope-scaled depth bias, in fitted texels per tan(N, L)")
      ->check(finiteRange(0.0, 100.0))
      ->capture_default_str();
  command.add_option("--normal-offset", o.fit.bias.normalOffsetTexels, "Normal offset, in fitted texels times (1 - N.L)")
      ->check(finiteRange(0.0, 100.0))
      ->capture_default_str();
  command.add_flag("--receiver-plane", o.fit.bias.receiverPlane,
                   "Adaptive depth bias (Dou et al. 2014): the point filter too compares against the receiver's plane at the "
                   "texel's centre, and the plane replaces the slope bias");
}

}  // namespace

void addSceneOptions(CLI::App& command, SceneOptions& o) {
  addSceneSourceOptions(command, o);
  addFrameOptions(command, o);
  addLightSizeOption(command, o);
  addFitOptions(command, o);
  addCasterOptions(command, o);
  addKeepAndLookupOptions(command, o);
  command.add_option("--copies", o.copies,
                     "Copies of the default scene's architecture (scales triangles: ~50k at 1, ~1M at 22)")
      ->check(integerRange(1, 64))
      ->capture_default_str();
  command.add_flag("--opaque-casters", o.opaqueCasters,
                   "Research: the light passes draw cut-outs (glTF MASK, BLEND) opaque while the camera passes and "
                   "the truth cut them out (the error ignoring alpha makes)");
  command.add_flag("--cutout", o.cutout,
                   "The default scene gains a cut-out caster: a lattice screen (an alpha-tested quad, glTF MASK) whose "
                   "holes the sun throws across the plaza");
  command.add_option("--lights", o.lamps,
                     "Lamps of the default scene, 0..64: points and spots with a range, on a grid over the plaza, "
                     "at dusk (each shaded with its shadow: --lamp-technique, compare's and bench's --lamp-techniques)")
      ->check(integerRange(0, kMaxDefaultSceneLamps))
      ->capture_default_str();
}

void addLampTechniqueOption(CLI::App& command, SceneOptions& o) {
  command
      .add_option_function<std::string>(
          "--lamp-technique",
          [&o](const std::string& v) {
            std::optional<LampShadowSettings> lamps;
            try {
              lamps = parseLampShadows(v);
            } catch (const std::invalid_argument& e) {
              throw CLI::ValidationError("--lamp-technique", e.what());
            }
            if (!lamps)
              throw CLI::ValidationError("--lamp-technique", "takes atlas@SIDE, fit-atlas@SIDE or per-light@RES (a power of two in "
                                                             "64..16384; flags +cache, +nocache, +cull, +nocull, and for fit-atlas "
                                                             "+split, +shadowed, +still) or none, not '" + v + "'");
            o.lampShadows = *lamps;
            o.given.insert("--lamp-technique");
          },
          "The lamps' technique (--lights, a file's lights), RULE@SIDE[/FILTER][+FLAG...]: atlas (Godot's quadrant "
          "rule), fit-atlas (the thesis' fit for every lamp) or per-light (each lamp its maps of SIDE^2), or none; "
          "/pcf3 by default; +cache, +nocull, fit-atlas also +shadowed, +still, +split (docs/reference/techniques.md)")
      ->type_name("ENTRY")
      ->default_str(toString(o.lampShadows));
}

CLI::Validator finiteRange(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) return "expected a number, got '" + text + "'";
        if (!std::isfinite(v)) return "expected a finite number, got '" + text + "'";
        if (v < lo || v > hi) return "must be in " + bound(lo) + ".." + bound(hi) + ", got " + text;
        return {};
      },
      "NUMBER in [" + bound(lo) + " - " + bound(hi) + "]");
}

CLI::Validator integerRange(long long lo, long long hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || end != text.c_str() + text.size()) return "expected an integer, got '" + text + "'";
        if (errno == ERANGE || v < lo || v > hi)
          return "must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", got " + text;
        return {};
      },
      "INT in [" + std::to_string(lo) + " - " + std::to_string(hi) + "]");
}

void requireWritableFolder(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw CommandError("cannot create output folder '" + folder + "': " + error.message());
  if (!std::filesystem::is_directory(folder, error))
    throw CommandError("output folder '" + folder + "' is not a folder");
  const std::filesystem::path probe = std::filesystem::path(folder) / ".shadowfit-write-test";
  {
    std::ofstream out(probe);
    if (!out || !(out << "ok") || !out.flush())
      throw CommandError("cannot write to output folder '" + folder + "'");
  }
  std::filesystem::remove(probe, error);
}

void requireWritableFile(const std::string& path) {
  std::error_code error;
  if (std::filesystem::exists(path, error))  // a folder or a device: refused before any probe
    if (const std::string problem = unwritableTarget(path); !problem.empty())
      throw CommandError("cannot write " + path + ": " + problem);
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  requireWritableFolder(folder.empty() ? std::string(".") : folder.string());  // made if missing
}

std::string printableMessage(const std::string& message) {
  auto shorten = [](const std::string& token) {
    const std::size_t keep = kMaxQuotedToken / 2 - 2;
    return token.size() <= kMaxQuotedToken ? token : token.substr(0, keep) + "..." + token.substr(token.size() - keep);
  };
  // Quoted tokens (what the user gave) longer than kMaxQuotedToken are cut in the middle. A quote
  // opens after no letter or digit and closes before none: an apostrophe ("the lamps' peers",
  // "don't") is text, not a quote.
  auto alnum = [&message](std::size_t at) { return at < message.size() && std::isalnum(static_cast<unsigned char>(message[at])); };
  auto findQuote = [&](std::size_t from, bool opening) {
    for (std::size_t q = message.find('\'', from); q != std::string::npos; q = message.find('\'', q + 1))
      if (opening ? q == 0 || !alnum(q - 1) : !alnum(q + 1)) return q;
    return std::string::npos;
  };
  std::string shortened;
  for (std::size_t i = 0; i < message.size();) {
    const std::size_t open = findQuote(i, true);
    const std::size_t close = open == std::string::npos ? std::string::npos : findQuote(open + 1, false);
    if (close == std::string::npos) {
      shortened += message.substr(i);
      break;
    }
    const std::string token = message.substr(open + 1, close - open - 1);
    shortened += message.substr(i, open + 1 - i);
    shortened += shorten(token);
    shortened += '\'';
    i = close + 1;
  }
  // So are long words (CLI11 names values unquoted).
  std::string words;
  for (std::size_t i = 0; i < shortened.size();) {
    const std::size_t end = std::min(shortened.find(' ', i), shortened.size());
    const std::string word = shortened.substr(i, end - i);
    words += shorten(word);
    if (end < shortened.size()) words += ' ';
    i = end + 1;
  }
  // Control bytes (a newline would break the one-line promise) as \xNN.
  std::string out;
  for (const char c : words) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7F) {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02X", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

void printError(const std::string& message) {
  std::fprintf(stderr, "shadowfit: error: %s\n", printableMessage(message).c_str());
}

}  // namespace shadowfit::cli
