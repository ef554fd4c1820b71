#include "cli/compare_lamps.hpp"

#include "cli/interrupt.hpp"
#include "cli/memory_budget.hpp"
#include "cli/technique_list.hpp"

#include "gl/gl_context.hpp"
#include "render/lamp_metrics_pass.hpp"
#include "reference/ray_scene.hpp"
#include "report/compare_report.hpp"
#include "report/image.hpp"
#include "report/lamp_report.hpp"
#include "report/metric_images.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>

namespace shadowfit::cli {
namespace {

// The sun's set in every entry: the lamps are what is measured, the sun's pass is the same for all.
constexpr int kSunResolution = 1024;

struct LampRun {
  LampTechniqueResult result;
  std::unique_ptr<Renderer> renderer;
  std::unique_ptr<LampMetricsPass> metrics;
};

struct WorstFrame {
  std::size_t index = 0;
  std::int64_t errors = -1;
  std::vector<std::uint64_t> truth;
  std::vector<LampSamples> samples;
  std::vector<Image> images;
};

std::uint64_t lampCompareBytes(const SceneOptions& options, const Scene& scene, const std::vector<LampTechnique>& techniques) {
  const std::uint64_t px = static_cast<std::uint64_t>(options.width) * static_cast<std::uint64_t>(options.height);
  std::uint64_t bytes = px * 8;  // the truth's bits
  for (const LampTechnique& t : techniques) {
    RenderSettings s = options.renderSettings(kSunResolution, FitTechnique::SceneBounds);
    s.lamps = t.settings;
    // The renderer, its lamps' map, the metrics targets (two RGBA32F, one RGBA32UI, depth), this
    // frame's and the worst frame's samples and images.
    bytes += rendererBytes(s) + lampShadowBytes(scene, s) + px * (3 * 16 + 4) + 2 * px * (2 * 16 + 16) + 2 * px * 4;
  }
  return bytes + sceneBytes(scene, static_cast<int>(techniques.size()), true);
}

// The frames of every technique, the truth traced once per frame over the receivers of all.
WorstFrame measure(const Scene& scene, std::vector<LampRun>& runs, LampCompareResults& results) {
  RayScene rays(scene);
  WorstFrame worst;
  double truthMs = 0.0;
  Progress progress(static_cast<int>(results.frameTimes.size()));
  std::size_t measured = 0;
  for (std::size_t f = 0; f < results.frameTimes.size() && !interrupted(); ++f, ++measured) {
    std::vector<LampSamples> samples;
    std::vector<Image> images;
    for (LampRun& run : runs) {
      run.renderer->render(results.frameTimes[f]);
      images.push_back(run.renderer->readColor());
      samples.push_back(run.metrics->run());
    }
    // Every entry draws the same receivers (no shadow decides them); their union is traced.
    LampSamples traced = samples.front();
    for (const LampSamples& s : samples)
      for (std::size_t i = 0; i < s.receives.size(); ++i) traced.receives[i] |= s.receives[i];
    const auto start = std::chrono::steady_clock::now();
    rays.update(runs.front().renderer->frame());
    std::vector<std::uint64_t> truth = rays.traceLampShadows(traced, results.lamps);
    truthMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::int64_t errors = 0;
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const LampShadows& lamps = *runs[k].renderer->lampShadows();
      LampFrameMetrics m = measureLamps(samples[k], truth, lamps.lamps(), lamps.layout(), lamps.views());
      errors += m.total.falseLit + m.total.falseShadow;
      runs[k].result.perFrame.push_back(std::move(m));
      runs[k].result.inViewMean += lamps.layout().inView;
      runs[k].result.unshadowedInViewMean += lamps.layout().unshadowedInView;
    }
    if (errors > worst.errors) worst = {f, errors, std::move(truth), std::move(samples), std::move(images)};
    progress.update(static_cast<int>(f + 1));
  }
  results.partial = measured < results.frameTimes.size();
  results.frameTimes.resize(measured);
  if (measured == 0) return worst;
  results.reportFrame = worst.index;
  results.truthMsPerFrame = truthMs / static_cast<double>(measured);
  for (LampRun& run : runs) {
    LampTechniqueResult& r = run.result;
    r.average = averageLampFrames(r.perFrame);
    r.inViewMean /= static_cast<double>(measured);
    r.unshadowedInViewMean /= static_cast<double>(measured);
    std::int64_t most = 0;
    for (std::size_t k = 0; k < r.average.perLamp.size(); ++k) {
      const std::int64_t e = r.average.perLamp[k].falseLit + r.average.perLamp[k].falseShadow;
      if (e > most) {
        most = e;
        r.worstLamp = static_cast<int>(k);
      }
    }
  }
  return worst;
}

void writeImages(const std::string& out, const LampCompareResults& results, const WorstFrame& worst) {
  for (std::size_t k = 0; k < results.techniques.size(); ++k) {
    const LampTechniqueResult& t = results.techniques[k];
    const std::filesystem::path folder = std::filesystem::path(out) / t.imageFolder;
    std::filesystem::create_directories(folder);
    writePng((folder / kFramePng).string(), worst.images[k]);
    writePng((folder / kErrorPng).string(), lampErrorMap(worst.samples[k], worst.truth, std::max(t.worstLamp, 0)));
  }
}

}  // namespace

std::string folderName(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (c == '/' || c == '@') c = '-';
  return out;
}

std::vector<LampTechnique> parseLampTechniqueList(const std::string& text) {
  std::vector<LampTechnique> out;
  std::set<std::string> seen;
  for (const std::string& entry : listEntries(text)) {
    const std::optional<LampShadowSettings> s = parseLampShadows(entry);
    if (!s)
      throw std::invalid_argument("'" + entry + "' is no lamps' technique (RULE@SIDE[/FILTER][+FLAG...]: per-light, atlas, fit-atlas, "
                                  "none); the main light's go in --techniques");
    if (!seen.insert(toString(*s)).second) throw std::invalid_argument("'" + entry + "' is listed twice (as " + toString(*s) + ")");
    out.push_back({entry, *s});
  }
  return out;
}

void addLampTechniquesOption(CLI::App& command, std::vector<LampTechnique>& specs) {
  command
      .add_option_function<std::string>(
          "--lamp-techniques",
          [&specs](const std::string& value) {
            try {
              specs = parseLampTechniqueList(value);
            } catch (const std::invalid_argument& e) {
              throw CLI::ValidationError("--lamp-techniques", e.what());
            }
          },
          "The lamps' techniques (--lights N, a file's lights), comma-separated RULE@SIDE[/FILTER][+FLAG...]: per-light, "
          "atlas (Godot's quadrant rule), fit-atlas (the thesis' fit for every lamp) or none; flags +cache, +nocull, fit-atlas "
          "also +shadowed, +still, +split (docs/reference/techniques.md). With --techniques: the frame measured whole");
}

int runLampCompare(const SceneOptions& options, const std::vector<LampTechnique>& techniques, const std::string& out,
                   const std::string& shownOut, LampCompareResults* kept) {
  const Scene scene = options.makeScene();
  const std::vector<Light> lamps = shadedLamps(scene.lights);
  if (lamps.empty())
    throw CommandError("--lamp-techniques " + techniques.front().name + " shadows the scene's lamps, and '" + options.scene +
                       "' has none (--lights N on the default scene, or a scene file's lights)");
  requireMemory("compare", lampCompareBytes(options, scene, techniques),
                std::to_string(techniques.size()) + " lamp techniques, " + sceneWhat(scene));
  HeadlessContext context;
  std::vector<LampRun> runs;
  LampCompareResults results;
  results.scene = scene.name;
  results.width = options.width;
  results.height = options.height;
  results.frameTimes = options.frameTimes();
  results.lamps = lamps;
  std::uint64_t textureBytes = 0;
  for (const LampTechnique& t : techniques) {
    RenderSettings s = options.renderSettings(kSunResolution, FitTechnique::SceneBounds);
    s.lamps = t.settings;
    textureBytes += rendererTextureBytes(s) + lampShadowBytes(scene, s);
  }
  requireGpuMemory("compare", textureBytes, std::to_string(techniques.size()) + " lamp techniques");
  for (const LampTechnique& t : techniques) {
    LampRun run;
    RenderSettings s = options.renderSettings(kSunResolution, FitTechnique::SceneBounds);
    s.lamps = t.settings;
    run.renderer = std::make_unique<Renderer>(scene, s);
    run.metrics = std::make_unique<LampMetricsPass>(*run.renderer);
    run.result.name = t.name;
    run.result.settings = t.settings;
    run.result.texels = run.renderer->lampShadows()->texels();
    run.result.imageFolder = folderName(t.name);
    runs.push_back(std::move(run));
  }
  const InterruptScope stopBetweenFrames;
  const WorstFrame worst = measure(scene, runs, results);
  if (results.frameTimes.empty()) {
    printError("interrupted before the first frame was measured; nothing written");
    return kExitInterrupted;
  }
  for (LampRun& run : runs) results.techniques.push_back(std::move(run.result));
  const std::filesystem::path folder(out);
  std::filesystem::create_directories(folder);
  writeImages(out, results, worst);
  writeLampMetricsJson((folder / "metrics.json").string(), results);
  writeLampHtmlReport((folder / "report.html").string(), results);
  printLampCompareTable(stdout, results, (std::filesystem::path(shownOut) / "report.html").string());
  if (kept != nullptr) *kept = results;
  if (results.partial) {
    printError("interrupted: wrote the " + std::to_string(results.frameTimes.size()) +
               " frames measured so far (metrics.json \"partial\": true)");
    return kExitInterrupted;
  }
  const std::int64_t pairs = results.techniques.front().average.total.receivers;
  const double minimum = kMinReceiverShare * static_cast<double>(options.width) * options.height * static_cast<double>(results.frameTimes.size());
  if (static_cast<double>(pairs) < minimum) {
    printError("only " + std::to_string(pairs) + " (pixel, lamp) receivers over " + std::to_string(results.frameTimes.size()) +
               " frame(s), under the 0.1% of the pixels a measurement needs (do the lamps reach what the camera sees?)");
    return kExitTooFewReceivers;
  }
  return kExitOk;
}

}  // namespace shadowfit::cli
