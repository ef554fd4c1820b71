// `shadowfit compare`: each technique against ray-traced truth on the same frames; writes
// metrics.json, report.html and per-technique images.
#include "cli/cli_common.hpp"
#include "cli/commands.hpp"
#include "cli/compare_lamps.hpp"
#include "cli/compare_suite.hpp"
#include "cli/interrupt.hpp"
#include "cli/memory_budget.hpp"
#include "cli/option_use.hpp"
#include "cli/results_folder.hpp"
#include "cli/technique_list.hpp"

#include "reference/cutout_region.hpp"
#include "reference/ray_scene.hpp"
#include "reference/shadow_metrics.hpp"
#include "render/metrics_pass.hpp"
#include "report/compare_report.hpp"
#include "report/frame_report.hpp"
#include "report/metric_images.hpp"
#include "report/suite_report.hpp"
#include "report/webp_animation.hpp"
#include "report/worst_stretch.hpp"

#include "gl/gl_context.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace shadowfit::cli {
namespace {

struct CompareCommandOptions : SceneOptions {
  bool inset = false;
  std::string techniques = "basic@1024,basic@2048,basic@4096";
  std::vector<TechniqueSpec> specs;
  std::vector<LampTechnique> lampSpecs;  // --lamp-techniques: the lamps are measured
  bool lightTechniquesGiven = false;     // --techniques written (with --lamp-techniques: both runs)
  std::string out = "out/compare";
  bool suite = false;  // --suite: the fixed views of cli/compare_suite.hpp, each its own run
  int suiteFramesCap = 0;  // --suite with --frames N: at most N frames a view
  int truthRays = kDefaultTruthRays;  // --truth-rays: an area light's shadow rays per receiver
  bool cutoutRegion = false;  // --cutout-region: measure the cut-outs' shadow region only
};

// One technique's renderer and metrics pass.
struct TechniqueRun {
  TechniqueResult result;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<MetricsPass> metrics;
};

// What the report's images are made from: the frame with the most errors so far.
struct ReportFrame {
  std::size_t index = 0;
  std::int64_t errors = -1;
  std::vector<Truth> truth;
  std::vector<float> visibility;  // an area light's truth; empty for a hard light
  std::vector<PixelSamples> samples;
  std::vector<Image> images;
};

// The animated stretch: a second of frames at the run's rate, but 8 to 60 frames; its error maps
// no wider than kAnimationWidth.
constexpr double kStretchSeconds = 1.0;
constexpr double kStretchMinFrames = 8.0, kStretchMaxFrames = 60.0;
constexpr int kAnimationWidth = 960;

constexpr int kMagnify = 4;

// Writes the technique's figures; returns its marked frame and crop for the strip.
std::pair<Image, Image> writeTechniqueImages(const std::string& folder, Image frame, const PixelSamples& samples,
                                             const ReportFrame& report, const PixelRect& crop, int layers) {
  const std::vector<Truth>& truth = report.truth;
  std::filesystem::create_directories(folder);
  Image magnified = cropMagnified(frame, crop, kMagnify);
  writePng(folder + "/" + kCropPng, magnified);
  const int thickness = std::max(2, frame.width / 400);
  strokeRect(frame, crop, {255, 40, 40, 255}, thickness);
  writePng(folder + "/" + kFramePng, frame);
  Image errors = errorMap(samples, truth);
  strokeRect(errors, crop, {255, 255, 0, 255}, thickness);
  writePng(folder + "/" + kErrorPng, errors);
  writePng(folder + "/" + kTexelsPng, texelDensityMap(samples));
  writePng(folder + "/" + kLayersPng, partitionMap(samples, layers));
  if (!report.visibility.empty()) writePng(folder + "/" + kVisibilityErrorPng, visibilityErrorMap(samples, truth, report.visibility));
  return {std::move(frame), std::move(magnified)};
}

// Thesis Fig. 3-2: the techniques side by side, each frame over its magnified crop, labelled.
void writeStrip(const std::string& path, const std::vector<std::string>& names,
                const std::vector<std::pair<Image, Image>>& panels) {
  if (panels.empty()) return;
  const int shrink = panels.front().first.width > 800 ? 2 : 1;
  const int cellW = panels.front().first.width / shrink, cellH = panels.front().first.height / shrink;
  const int label = 28, gap = 6;
  const int cols = static_cast<int>(panels.size());
  Image strip = makeImage(cols * (cellW + gap) + gap, label + 2 * cellH + 3 * gap, {255, 255, 255, 255});
  for (int i = 0; i < cols; ++i) {
    const int x = gap + i * (cellW + gap);
    const std::string caption = std::string(1, static_cast<char>('A' + i)) + ") " + names[static_cast<std::size_t>(i)];
    drawText(strip, x, 6, caption, {0, 0, 0, 255}, 2);
    blit(strip, downsample(panels[static_cast<std::size_t>(i)].first, shrink), x, label);
    const Image& crop = panels[static_cast<std::size_t>(i)].second;
    blit(strip, downsample(crop, std::max(1, crop.width / cellW)), x, label + cellH + gap);
  }
  writePng(path, strip);
}

// What the measurement hands the writers: the results, the frame the images show and the
// stretch the animations show.
struct CompareMeasurement {
  CompareResults results;
  ReportFrame worst;
  WorstStretch stretch{1};
};

std::size_t stretchFrames(const CompareCommandOptions& options) {
  return static_cast<std::size_t>(std::clamp(std::round(kStretchSeconds * options.fps), kStretchMinFrames, kStretchMaxFrames));
}
int animationShrink(const CompareCommandOptions& options) { return (options.width + kAnimationWidth - 1) / kAnimationWidth; }

// What a compare run measures side by side, for its memory messages.
std::string compareWhat(const CompareCommandOptions& options) {
  int largest = 0;
  for (const TechniqueSpec& spec : options.specs) largest = std::max(largest, spec.shadowResolution);
  return std::to_string(options.specs.size()) + " technique" + (options.specs.size() == 1 ? "" : "s") + " at " +
         std::to_string(options.width) + "x" + std::to_string(options.height) + ", maps up to " + std::to_string(largest) +
         "^2";
}

// Refuses a run whose techniques cannot all fit in memory at once (they are measured side by side).
void requireCompareMemory(const CompareCommandOptions& options, const Scene& scene) {
  std::uint64_t bytes = static_cast<std::uint64_t>(options.width) * static_cast<std::uint64_t>(options.height) * 3;  // truth
  for (const TechniqueSpec& spec : options.specs)
    bytes += compareBytesPerTechnique(options.renderSettings(spec), static_cast<int>(stretchFrames(options)),
                                      animationShrink(options));
  bytes += sceneBytes(scene, static_cast<int>(options.specs.size()), true);  // a renderer per technique, and the truth
  requireMemory("compare", bytes, compareWhat(options) + ", " + sceneWhat(scene));
}

// The same for the GPU's textures, once the context is current.
void requireCompareGpuMemory(const CompareCommandOptions& options) {
  std::uint64_t bytes = 0;
  for (const TechniqueSpec& spec : options.specs) bytes += compareTextureBytesPerTechnique(options.renderSettings(spec));
  requireGpuMemory("compare", bytes, compareWhat(options));
}

std::vector<TechniqueRun> makeRuns(const Scene& scene, const CompareCommandOptions& options) {
  std::vector<TechniqueRun> runs;
  for (const TechniqueSpec& spec : options.specs) {
    TechniqueRun run;
    run.result.spec = spec;
    run.result.spec.faces = options.lightType() == LightType::Point ? 6 : 1;
    run.result.imageFolder = folderName(spec.name);
    RenderSettings settings = options.renderSettings(spec);
    run.result.spec.warp = warpsFit(settings.fit);  // +warp where it serves
    settings.inset = options.inset;  // drawn on the colour image only; the metrics pass is separate
    run.renderer = std::make_unique<Renderer>(scene, settings);
    run.metrics = std::make_unique<MetricsPass>(*run.renderer);
    runs.push_back(std::move(run));
  }
  return runs;
}

// What every technique of a frame is measured against: the hard truth (with --cutout-region only
// the cut-outs' shadow region's receivers) and, for an area light, its visibility per pixel.
class FrameTruth {
 public:
  FrameTruth(const Scene& scene, const CompareCommandOptions& options)
      : light_(scene.light(options.lightType())), truthRays_(options.truthRays), rays_(scene) {
    if (!options.cutoutRegion) return;
    region_ = std::make_unique<CutoutShadowRegion>(scene);
    if (!region_->any()) throw CommandError("--cutout-region: '" + scene.name + "' has no cut-out surface (the default scene's is --cutout)");
  }

  // Traces `frame` from the receivers of `samples` (visibility only for a light with a size).
  void trace(const SceneFrame& frame, const PixelSamples& samples, std::vector<Truth>& truth, std::vector<float>& visibility) {
    const auto start = std::chrono::steady_clock::now();
    rays_.update(frame);
    truth = rays_.traceShadows(samples, light_);
    if (region_) {
      region_->update(frame);
      truth = region_->restrict(samples, light_, std::move(truth));
    }
    visibility.clear();
    if (light_.size > 0.0f) visibility = rays_.traceVisibility(samples, light_, truthRays_);
    milliseconds_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }
  double milliseconds() const { return milliseconds_; }  // all frames' tracing

 private:
  const Light& light_;
  int truthRays_;
  RayScene rays_;
  std::unique_ptr<CutoutShadowRegion> region_;
  double milliseconds_ = 0.0;
};

// The run's description before its frames: scene, light, size, frame times, the truth's kind.
CompareResults describeRun(const Scene& scene, const CompareCommandOptions& options) {
  const Light& light = scene.light(options.lightType());
  CompareResults results;
  results.scene = scene.name;
  results.light = options.light;
  results.width = options.width;
  results.height = options.height;
  results.frameTimes = options.frameTimes();
  results.cutoutRegion = options.cutoutRegion;
  if (light.size > 0.0f) {
    results.lightSize = light.type == LightType::Sun ? glm::degrees(static_cast<double>(light.size)) : light.size;
    results.truthRays = options.truthRays;
  }
  return results;
}

// Renders every technique on every frame, traces the truth once per frame (every technique sees
// the same camera), measures each against it (and against its previous frame: the flips), and
// keeps the frame with the most errors and the stretch with the most flips.
CompareMeasurement measureTechniques(const Scene& scene, const CompareCommandOptions& options) {
  FrameTruth tracer(scene, options);  // first: a scene without cut-outs refuses --cutout-region at once
  std::vector<TechniqueRun> runs = makeRuns(scene, options);
  CompareMeasurement m;
  CompareResults& results = m.results;
  results = describeRun(scene, options);
  m.stretch = WorstStretch(stretchFrames(options));
  const int shrink = animationShrink(options);
  std::vector<PixelSamples> previousSamples;  // the last frame, for temporal flips
  std::vector<Truth> previousTruth;
  Progress progress(static_cast<int>(results.frameTimes.size()));
  std::size_t measured = 0;
  for (std::size_t f = 0; f < results.frameTimes.size() && !interrupted(); ++f, ++measured) {
    std::vector<PixelSamples> samples;
    std::vector<Image> images;
    for (TechniqueRun& run : runs) {
      run.renderer->render(results.frameTimes[f]);
      images.push_back(run.renderer->readColor());
      samples.push_back(run.metrics->run());
    }
    std::vector<Truth> truth;
    std::vector<float> visibility;
    tracer.trace(runs.front().renderer->frame(), samples.front(), truth, visibility);
    StretchFrame stretchFrame{f, 0, 0, {}};  // its errors, summed over the techniques, also pick the worst frame
    for (std::size_t k = 0; k < runs.size(); ++k) {
      ShadowMetrics metrics = measureShadows(samples[k], truth);
      if (!visibility.empty()) metrics.soft = measureSoftShadows(samples[k], truth, visibility);
      std::vector<TemporalState> temporal;
      if (f > 0) temporal = classifyTemporal(previousSamples[k], previousTruth, samples[k], truth);
      setTemporalFlips(metrics, temporal);
      runs[k].result.perFrame.push_back(metrics);
      const LightFitter& fitter = runs[k].renderer->fitter();
      if (analysesView(fitter.settings()) && fitter.layerCount() > 1) runs[k].result.tilesPerFrame.push_back(probe::readUsesTiles(fitter));
      stretchFrame.errors += static_cast<std::int64_t>(std::llround(metrics.mismatch * static_cast<double>(metrics.receivers)));
      stretchFrame.flips += std::count(temporal.begin(), temporal.end(), TemporalState::Flipped);
      stretchFrame.images.push_back(downsample(errorMap(samples[k], truth, temporal), shrink));
    }
    const std::int64_t errors = stretchFrame.errors;
    m.stretch.add(std::move(stretchFrame));
    if (f + 1 < results.frameTimes.size()) {
      previousSamples = samples;
      previousTruth = truth;
    }
    if (errors > m.worst.errors)
      m.worst = {f, errors, std::move(truth), std::move(visibility), std::move(samples), std::move(images)};
    progress.update(static_cast<int>(f + 1));
  }
  // Interrupted: the frames measured so far are the run.
  results.partial = measured < results.frameTimes.size();
  results.frameTimes.resize(measured);
  if (measured == 0) return m;
  results.reportFrame = m.worst.index;
  results.stretchFirst = m.stretch.frames().front().index;
  results.stretchLast = m.stretch.frames().back().index;
  results.truthMsPerFrame = tracer.milliseconds() / static_cast<double>(results.frameTimes.size());
  for (TechniqueRun& run : runs) {
    run.result.average = averageOverFrames(run.result.perFrame);
    results.techniques.push_back(std::move(run.result));
  }
  return m;
}

// Each technique's error maps over the stretch, as an animated WebP at the run's frame rate.
void writeAnimations(const std::string& out, const CompareMeasurement& m, double fps) {
  const int frameMs = std::clamp(static_cast<int>(std::lround(1000.0 / fps)), 20, 1000);
  for (std::size_t k = 0; k < m.results.techniques.size(); ++k) {
    std::vector<Image> frames;
    for (const StretchFrame& f : m.stretch.frames()) frames.push_back(f.images[k]);
    const std::filesystem::path folder = std::filesystem::path(out) / m.results.techniques[k].imageFolder;
    writeAnimatedWebp((folder / kAnimationWebp).string(), frames, frameMs);
  }
}

// Each technique's figures of the worst frame, and the strip of all of them.
void writeImages(const std::string& out, const CompareMeasurement& m) {
  const CompareResults& results = m.results;
  std::vector<std::vector<ShadowError>> errorMaps;
  for (const PixelSamples& s : m.worst.samples) errorMaps.push_back(classifyErrors(s, m.worst.truth));
  const PixelRect crop = worstWindow(errorMaps, results.width, results.height, std::max(8, results.width / 8),
                                     std::max(8, results.height / 8));
  std::vector<std::pair<Image, Image>> panels;
  std::vector<std::string> names;
  for (std::size_t k = 0; k < results.techniques.size(); ++k) {
    const TechniqueResult& result = results.techniques[k];
    panels.push_back(writeTechniqueImages((std::filesystem::path(out) / result.imageFolder).string(), m.worst.images[k],
                                          m.worst.samples[k], m.worst, crop, result.spec.layers()));
    names.push_back(result.spec.name);
  }
  writeStrip((std::filesystem::path(out) / kStripPng).string(), names, panels);
  if (!m.worst.visibility.empty() && !m.worst.samples.empty())
    writePng((std::filesystem::path(out) / kTruthVisibilityPng).string(),
             visibilityMap(m.worst.samples.front(), m.worst.truth, m.worst.visibility));
}

// One view's run, written into `folder` (a fresh one); `options.out` is where its results will be
// once moved into place (the paths printed). `kept`: where its results go (the suite's summary).
int runView(const CompareCommandOptions& options, const std::string& folder, CompareResults* kept = nullptr) {
  if (options.specs.empty()) return runLampCompare(options, options.lampSpecs, folder, options.out);
  const Scene scene = options.makeScene();
  requireCompareMemory(options, scene);
  warnIgnoredOptions(options, scene, options.specs);
  HeadlessContext context;
  requireCompareGpuMemory(options);
  const InterruptScope stopBetweenFrames;
  const CompareMeasurement m = measureTechniques(scene, options);
  if (m.results.frameTimes.empty()) {
    printError("interrupted before the first frame was measured; nothing written");
    return kExitInterrupted;
  }
  const std::filesystem::path out(folder);
  std::filesystem::create_directories(out);
  writeImages(folder, m);
  writeAnimations(folder, m, options.fps);
  writeMetricsJson((out / "metrics.json").string(), m.results);
  writeHtmlReport((out / "report.html").string(), m.results);
  printCompareTable(stdout, m.results, (std::filesystem::path(options.out) / "report.html").string());
  if (kept != nullptr) *kept = m.results;
  if (m.results.partial) {
    printError("interrupted: wrote the " + std::to_string(m.results.frameTimes.size()) +
               " frames measured so far (metrics.json \"partial\": true)");
    return kExitInterrupted;
  }
  if (m.results.tooFewReceivers()) {
    const ShadowMetrics& seen = m.results.techniques.front().average;
    printError("only " + std::to_string(seen.receivers) + " receivers over " + std::to_string(m.results.frameTimes.size()) +
               " frame(s), under the " + std::to_string(m.results.minimumReceivers()) +
               " (0.1% of the pixels) a measurement needs: its 0% mismatch measures nothing (does the camera see the "
               "scene?); metrics.json \"too_few_receivers\": true");
    return kExitTooFewReceivers;
  }
  return kExitOk;
}

// The run into a staging folder in --out, moved into place once it has written its results
// (cli/results_folder.hpp): a failed run leaves the earlier one whole.
template <class Run>
int runStaged(const std::string& out, Run run) {
  requireWritableFolder(out);
  const EarlierRun earlier = findEarlierRun(out);  // a foreign metrics.json is refused first
  StagedResults staged(out);
  try {
    const int code = run(staged.folder());
    if (staged.written()) staged.commit(earlier);
    return code;
  } catch (const IoError& e) {  // a failed write: say that nothing of --out changed
    if (staged.committing()) throw;
    throw IoError(std::string(e.what()) + " ('" + out + "' keeps its earlier results)");
  }
}

// Both lists: the main light's run, the lamps' run in lamps/ (the lamps shaded in the light's run
// by the first lamp technique), and the frame's table of every pairing (frame.json).
int runFrame(const CompareCommandOptions& options, const std::string& folder) {
  CompareCommandOptions light = options;
  light.lampShadows = options.lampSpecs.front().settings;
  CompareResults lightResults;
  const int lightCode = runView(light, folder, &lightResults);
  if (lightCode == kExitInterrupted || lightResults.frameTimes.empty()) return lightCode;
  CompareCommandOptions lamps = options;
  lamps.specs.clear();
  LampCompareResults lampResults;
  const std::string lampsOut = (std::filesystem::path(options.out) / "lamps").string();
  const int lampCode = runLampCompare(lamps, options.lampSpecs, (std::filesystem::path(folder) / "lamps").string(), lampsOut, &lampResults);
  if (lampResults.techniques.empty() || lampResults.frameTimes.empty()) return std::max(lightCode, lampCode);
  const std::vector<FramePairing> pairings = pairFrames(lightResults, lampResults);
  printFrameTable(stdout, pairings, options.light);
  writeFrameJson((std::filesystem::path(folder) / "frame.json").string(), pairings, options.light,
                 std::min(lightResults.frameTimes.size(), lampResults.frameTimes.size()));
  return std::max(lightCode, lampCode);
}

int runCompare(const CompareCommandOptions& options) {
  return runStaged(options.out, [&](const std::string& folder) {
    return !options.specs.empty() && !options.lampSpecs.empty() ? runFrame(options, folder) : runView(options, folder);
  });
}

// The view's options: its scene, camera and light, and the techniques its light can serve (the
// others named on stderr).
CompareCommandOptions suiteViewOptions(const CompareCommandOptions& options, const SuiteView& view) {
  CompareCommandOptions o = options;
  static_cast<SceneOptions&>(o) = sceneOptionsFor(options, view, options.suiteFramesCap);
  o.out = (std::filesystem::path(options.out) / view.name).string();
  for (const auto& [own, given] : {std::pair{"--lights", options.lamps != 0}, {"--copies", options.copies != 1}, {"--cutout", options.cutout}})
    if (view.scene != "default" && given) {
      std::fflush(stdout);
      std::fprintf(stderr, "suite: %s leaves out %s (the default scene's; the view is on '%s')\n", view.name.c_str(), own, view.scene.c_str());
    }
  o.specs.clear();
  for (const TechniqueSpec& spec : parseTechniqueList(options.techniques)) {
    try {
      checkLayersServable({spec}, o.fit, o.lightType());
      o.specs.push_back(spec);
    } catch (const CLI::ValidationError& e) {
      std::fflush(stdout);  // in order with the tables
      std::fprintf(stderr, "suite: %s leaves out %s (%s)\n", view.name.c_str(), spec.name.c_str(), e.what());
    }
  }
  return o;
}

// --suite: every view of cli/compare_suite.hpp in turn, each a compare run into its own folder,
// then the summary and suite.json, all moved into --out together. A view that fails its receivers'
// check is reported and the suite goes on; an interrupt ends it there, the views measured so far
// its results (suite.json "partial": true).
int runSuite(const CompareCommandOptions& options) {
  return runStaged(options.out, [&](const std::string& folder) {
    const InterruptScope stopBetweenViews;
    std::vector<SuiteViewResult> done;
    int exitCode = kExitOk;
    for (const SuiteView& view : suiteViews()) {
      if (interrupted()) {
        exitCode = kExitInterrupted;
        break;
      }
      const CompareCommandOptions o = suiteViewOptions(options, view);
      std::printf("== %s: %s\n", view.name.c_str(), view.about.c_str());
      if (o.lightType() == LightType::Point) std::printf("(the point light serves KxRES as six cube faces of K layers of RES^2)\n");
      if (o.specs.empty()) continue;
      SuiteViewResult result{view.name, view.about, {}};
      const int code = runView(o, (std::filesystem::path(folder) / view.name).string(), &result.results);
      if (!result.results.frameTimes.empty()) done.push_back(std::move(result));
      exitCode = std::max(exitCode, code);
      if (code == kExitInterrupted) break;
    }
    if (done.empty()) return exitCode;
    printSuiteSummary(stdout, done);
    writeSuiteJson((std::filesystem::path(folder) / "suite.json").string(), done, exitCode == kExitInterrupted);
    std::printf("wrote %s and a folder per view beside it\n", (std::filesystem::path(options.out) / "suite.json").string().c_str());
    return exitCode;
  });
}

}  // namespace

CommandRunner addCompareCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "compare", "Measure techniques against ray-traced (Embree) truth; writes metrics.json and report.html");
  auto options = std::make_shared<CompareCommandOptions>();
  addSceneOptions(*command, *options);
  command
      ->add_option_function<std::string>(
          "--techniques",
          [options](const std::string& value) {
            try {
              options->specs = parseTechniqueList(value);
            } catch (const std::invalid_argument& e) {
              throw CLI::ValidationError("--techniques", e.what());
            }
            options->techniques = value;
            options->lightTechniquesGiven = true;
          },
          "The main light's techniques, comma-separated TECH@[Kx]RES[/FILTER][+FLAG...] (as render's --technique; "
          "docs/reference/techniques.md), e.g. basic@2048,fit-shadowed@4x1024/pcf5")
      ->default_str(options->techniques);
  addLampTechniquesOption(*command, options->lampSpecs);
  command->add_option("--truth-rays", options->truthRays,
                      "Shadow rays per receiver for an area light's truth (--light-size above 0), 1..4096")
      ->check(integerRange(1, 4096))
      ->capture_default_str();
  command->add_flag("--cutout-region", options->cutoutRegion,
                    "Measure only the receivers in the cut-out casters' shadow: those the cut-out surfaces, drawn "
                    "opaque, shadow and nothing else does (where honouring alpha matters; with --cutout on the default scene)");
  command->add_flag("--inset", options->inset, "Draw each technique's shadow-map layers along its frames' bottom edge");
  command->add_flag("--suite", options->suite,
                    "Run the fixed views of the suite (default path, walker close-up, box, smooth, point light, spot), "
                    "each into its own folder under --out, and print a summary (suite.json); --frames N caps each view's frames");
  command->parse_complete_callback([options, command]() {
    if (options->suite) {
      for (const char* fixed : kSuiteFixedOptions)
        if (command->count(fixed) > 0) throw CLI::ValidationError("--suite", std::string("sets each view's own ") + fixed + "; drop it");
      if (!options->lampSpecs.empty()) throw CLI::ValidationError("--suite", "measures the sun, spot and point light, not --lamp-techniques");
      if (options->lightSize)
        throw CLI::ValidationError("--suite", "mixes the sun (--light-size in degrees) with local lights (in metres); drop --light-size");
      options->suiteFramesCap = command->count("--frames") > 0 ? options->frames : 0;
      return;
    }
    if (command->count("--truth-rays") > 0 && !(options->lightSize.value_or(0.0) > 0.0))
      warnOnce("--truth-rays sets an area light's truth; without --light-size above 0 the truth is hard and it is ignored");
    if (!options->lampSpecs.empty() && options->cutoutRegion)
      throw CLI::ValidationError("--cutout-region", "measures the main light's techniques; the lamps' are measured over every (pixel, lamp) receiver");
    if (!options->lampSpecs.empty() && !options->lightTechniquesGiven) return;  // the lamps alone
    checkLayersServable(options->specs.empty() ? parseTechniqueList(options->techniques) : options->specs,
                        options->fit, options->lightType());
  });
  addOutOption(*command, options->out);
  return [options]() {
    if (options->suite) return runSuite(*options);
    if (options->specs.empty() && (options->lampSpecs.empty() || options->lightTechniquesGiven))
      options->specs = parseTechniqueList(options->techniques);
    return runCompare(*options);
  };
}

}  // namespace shadowfit::cli
