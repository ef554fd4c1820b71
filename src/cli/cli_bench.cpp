// `shadowfit bench`: per-pass GPU timings and frame times of several configurations, run frame by
// frame in alternation (A B A B ..., the order reversed every other frame) so that machine drift
// cancels in the ratios; the thesis' Tables 3-1 and 4-1 as presets; the reduction's bandwidth
// against a plain copy of the same texture.
#include "cli/cli_common.hpp"
#include "cli/commands.hpp"
#include "cli/compare_lamps.hpp"
#include "cli/memory_budget.hpp"
#include "cli/option_use.hpp"
#include "util/atomic_file.hpp"
#include "cli/technique_list.hpp"

#include "gl/gl_context.hpp"

#include "report/svg_plot.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

namespace shadowfit::cli {
namespace {

struct BenchCommandOptions : SceneOptions {
  std::string techniques = "basic@2048,fit-visible@2048,fit-shadowed@2048";
  std::string table;
  int warmup = 3;
  int shadowResolution = 2048;
  std::string json;
  std::string sweep;  // triangles | size | shadow-res | lights
  std::vector<LampTechnique> lampSpecs;  // --lamp-techniques
  bool lightTechniquesGiven = false;     // --techniques written (with --lamp-techniques: every pairing)
};

struct Config {
  std::string name;
  RenderSettings settings;
};

struct Series {
  std::vector<double> frameMs, cpuMs;
  std::array<std::vector<double>, kPassCount> passMs;
  long long lampSlotsFilled = 0, lampCacheHits = 0;  // over the timed frames (lamp configurations)
};

// The share of the timed frames' lamp slots that started from the cache (cached configurations).
std::optional<double> lampHitRate(const Config& c, const Series& s) {
  if (!c.settings.lamps.cache || s.lampSlotsFilled == 0) return std::nullopt;
  return static_cast<double>(s.lampCacheHits) / static_cast<double>(s.lampSlotsFilled);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double position = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(position);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (position - static_cast<double>(lo));
}

std::vector<Config> makeConfigs(const BenchCommandOptions& o) {
  std::vector<Config> configs;
  auto add = [&](const std::string& name, FitTechnique technique, const ShadowFilter& filter, int res,
                 std::optional<Reduction> reduction) {
    Config c{name, o.renderSettings(res, technique, filter)};
    if (reduction) c.settings.fit.research.reduction = *reduction;
    configs.push_back(c);
  };
  const std::string res = std::to_string(o.shadowResolution);
  if (o.table == "3-1") {
    // Thesis Table 3-1: basic, frustum 1 (visible pixels), frustum 2 (shadowed pixels).
    add("basic@" + res, FitTechnique::SceneBounds, {}, o.shadowResolution, std::nullopt);
    add("fit-visible@" + res, FitTechnique::VisiblePixels, {}, o.shadowResolution, std::nullopt);
    add("fit-shadowed@" + res, FitTechnique::ShadowedPixels, {}, o.shadowResolution, std::nullopt);
    // The keep test as it was (nine S' fetches per pixel), paired with today's in the same run.
    add("fit-shadowed@" + res + " keep nine", FitTechnique::ShadowedPixels, {}, o.shadowResolution, std::nullopt);
    configs.back().settings.fit.research.keepTest = KeepTest::Neighbourhood;
    // The thesis' counting buffer (§3.2): no S' pass.
    add("fit-counted@" + res, FitTechnique::CountedPixels, {}, o.shadowResolution, std::nullopt);
  } else if (o.table == "4-1") {
    // Thesis Table 4-1: bounding rectangle disabled, computed on the CPU, on the GPU.
    add("rectangle off (basic@" + res + ")", FitTechnique::SceneBounds, {}, o.shadowResolution, std::nullopt);
    add("rectangle on CPU (fit-visible)", FitTechnique::VisiblePixels, {}, o.shadowResolution, Reduction::Cpu);
    add("rectangle on GPU (fit-visible)", FitTechnique::VisiblePixels, {}, o.shadowResolution, Reduction::GpuMultiGroup);
    add("GPU, single group (fit-visible)", FitTechnique::VisiblePixels, {}, o.shadowResolution, Reduction::GpuSingleGroup);
  } else if (!o.lampSpecs.empty() && !o.lightTechniquesGiven) {
    // The lamps alone: the sun's basic set is the same in each, the lamps' pass is what differs.
    for (const LampTechnique& t : o.lampSpecs) {
      Config c{t.name, o.renderSettings(1024, FitTechnique::SceneBounds)};
      c.settings.lamps = t.settings;
      configs.push_back(c);
    }
  } else if (!o.lampSpecs.empty()) {
    // The frame whole: every light technique with every lamp technique.
    for (const TechniqueSpec& spec : parseTechniqueList(o.techniques))
      for (const LampTechnique& t : o.lampSpecs) {
        Config c{spec.name + " + " + t.name, o.renderSettings(spec)};
        c.settings.lamps = t.settings;
        configs.push_back(c);
      }
  } else {
    for (const TechniqueSpec& spec : parseTechniqueList(o.techniques)) configs.push_back({spec.name, o.renderSettings(spec)});
  }
  return configs;
}

// Time of copying `texture` (RGBA32F or DEPTH32F) into a twin, median of a few runs: the GPU
// time from a GL_TIME_ELAPSED query, or, where the driver does the copy outside the timed GPU
// work (llvmpipe copies on the CPU inside the call), the wall time of copy + glFinish less that
// of glFinish alone, whichever is larger. One texel of the twin is read back inside the timing so
// a driver that defers the copy must have done it.
double copyMilliseconds(GLuint texture, GLenum format, int width, int height) {
  gl::Texture twin = gl::createTexture(GL_TEXTURE_2D);
  glTextureStorage2D(twin.id(), 1, format, width, height);
  std::vector<double> ms;
  for (int i = 0; i < 9; ++i) {
    glFinish();
    const auto idleStart = std::chrono::steady_clock::now();
    glFinish();
    const double idle = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - idleStart).count();
    gl::TimerQuery query;
    const auto start = std::chrono::steady_clock::now();
    query.begin();
    glCopyImageSubData(texture, GL_TEXTURE_2D, 0, 0, 0, 0, twin.id(), GL_TEXTURE_2D, 0, 0, 0, 0, width, height, 1);
    query.end();
    float texel[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const bool depth = format == GL_DEPTH_COMPONENT32F;
    glGetTextureSubImage(twin.id(), 0, width / 2, height / 2, 0, 1, 1, 1, depth ? GL_DEPTH_COMPONENT : GL_RGBA, GL_FLOAT,
                         sizeof(texel), texel);
    const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    ms.push_back(std::max(static_cast<double>(query.resultNs()) * 1e-6, wall - idle));
  }
  return percentile(ms, 0.5);
}

struct Measurement {
  std::vector<std::unique_ptr<Renderer>> renderers;
  std::vector<Series> series;
};

// Renders the frames for every configuration, alternating (A B C, then C B A, ...).
Measurement measure(const Scene& scene, const std::vector<Config>& configs, const BenchCommandOptions& options) {
  Measurement m;
  for (const Config& c : configs) m.renderers.push_back(std::make_unique<Renderer>(scene, c.settings));
  m.series.resize(configs.size());
  // Every frame index renders twice per configuration (untimed, then timed): renderer frames
  // 0 .. 2 * warmup - 1 are the warm-up.
  auto record = [&](std::size_t k, const std::vector<PassTimes>& arrived) {
    for (const PassTimes& p : arrived) {
      if (p.frame < 2 * static_cast<std::uint64_t>(options.warmup)) continue;
      for (std::size_t pass = 0; pass < kPassCount; ++pass)
        if (p.ms[pass]) m.series[k].passMs[pass].push_back(*p.ms[pass]);
    }
  };
  const std::vector<double> times = options.frameTimes();
  const int total = options.warmup + static_cast<int>(times.size());
  Progress progress(total);
  std::vector<std::pair<long long, long long>> lampCountersAtStart(configs.size());
  auto lampCounters = [&](std::size_t k) {
    const LampShadows* lamps = m.renderers[k]->lampShadows();
    return lamps ? std::pair{lamps->slotsFilled(), lamps->cacheHits()} : std::pair{0LL, 0LL};
  };
  for (int f = 0; f < total; ++f) {
    if (f == options.warmup)
      for (std::size_t k = 0; k < configs.size(); ++k) lampCountersAtStart[k] = lampCounters(k);
    const double t = times[static_cast<std::size_t>(std::max(0, f - options.warmup)) % times.size()];
    // Each frame twice per configuration: untimed for the wall and CPU times (queries can cost
    // frame time themselves), then with the pass queries for the GPU times.
    std::vector<LampShadows::CacheState> lampCaches(configs.size());
    for (bool timed : {false, true}) {
      for (std::size_t n = 0; n < configs.size(); ++n) {
        const std::size_t k = (f % 2 == 0) ? n : configs.size() - 1 - n;
        m.renderers[k]->timers().setEnabled(timed);
        // The timed render meets the lamps' cache as the untimed one did (LampShadows::CacheState).
        if (LampShadows* lamps = m.renderers[k]->lampShadows()) {
          if (timed) lamps->restoreCacheState(lampCaches[k]);
          else lampCaches[k] = lamps->cacheState();
        }
        const auto start = std::chrono::steady_clock::now();
        m.renderers[k]->render(t);
        const auto submitted = std::chrono::steady_clock::now();
        glFinish();
        const auto done = std::chrono::steady_clock::now();
        if (!timed && f >= options.warmup) {
          m.series[k].frameMs.push_back(std::chrono::duration<double, std::milli>(done - start).count());
          m.series[k].cpuMs.push_back(std::chrono::duration<double, std::milli>(submitted - start).count());
        }
        if (timed) record(k, m.renderers[k]->timers().collect());
      }
    }
    progress.update(f + 1);
  }
  for (std::size_t k = 0; k < configs.size(); ++k) {
    record(k, m.renderers[k]->timers().drain());
    const auto [filled, hits] = lampCounters(k);
    m.series[k].lampSlotsFilled = filled - lampCountersAtStart[k].first;
    m.series[k].lampCacheHits = hits - lampCountersAtStart[k].second;
  }
  return m;
}

// One value of a sweep: its label (empty: the scene's triangle count, known once it is built) and
// the options it runs with.
struct SweepPoint {
  std::string label;
  BenchCommandOptions options;
};

std::vector<SweepPoint> sweepPoints(const BenchCommandOptions& options) {
  using Point = SweepPoint;
  std::vector<Point> points;
  if (options.sweep == "triangles") {
    for (int copies : {1, 2, 5, 10, 22}) {
      Point p{"", options};
      p.options.copies = copies;
      points.push_back(p);
    }
  } else if (options.sweep == "size") {
    for (auto [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}, std::pair{3840, 2160}}) {
      Point p{std::to_string(w) + "x" + std::to_string(h), options};
      p.options.width = w;
      p.options.height = h;
      points.push_back(p);
    }
  } else if (options.sweep == "lights") {
    for (int lamps : {1, 4, 16, 64}) {
      Point p{std::to_string(lamps), options};
      p.options.lamps = lamps;
      points.push_back(p);
    }
  } else {
    for (int res : {1024, 2048, 4096, 8192}) {
      Point p{std::to_string(res) + "^2", options};
      p.options.shadowResolution = res;
      p.options.techniques.clear();
      for (TechniqueSpec spec : parseTechniqueList(options.techniques)) {
        spec.shadowResolution = res;
        p.options.techniques += (p.options.techniques.empty() ? "" : ",") + spec.text();
      }
      points.push_back(p);
    }
  }
  return points;
}

// The sweep's medians: frame time per configuration and point, and each pass's (-1 where a
// configuration has no such pass).
struct SweepSeries {
  std::vector<std::string> labels, names;
  std::vector<std::vector<double>> frameMs;                         // [config][point]
  std::vector<std::array<std::vector<double>, kPassCount>> passMs;  // [config][pass][point]
  std::vector<std::vector<double>> lampHits;                        // [config][point], -1 uncached
};

SweepSeries measureSweep(std::vector<SweepPoint>& points, const BenchCommandOptions& options) {
  SweepSeries series;
  auto& [labels, names, frameMs, passMs, lampHits] = series;
  for (SweepPoint& point : points) {
    const Scene scene = point.options.makeScene();
    if (point.label.empty()) point.label = std::to_string(scene.triangleCount() / 1000) + "k";
    labels.push_back(point.label);
    const std::vector<Config> configs = makeConfigs(point.options);
    const Measurement m = measure(scene, configs, point.options);
    if (names.empty()) {
      // Named without the swept resolution, which differs from point to point.
      for (const Config& c : configs)
        names.push_back(options.sweep == "shadow-res" ? c.name.substr(0, c.name.find('@')) + (c.settings.fit.filter.kind == ShadowFilter::Kind::Point ? "" : "/" + c.settings.fit.filter.name())
                                                      : c.name);
      frameMs.resize(configs.size());
      passMs.resize(configs.size());
      lampHits.resize(configs.size());
    }
    std::printf("%s = %s\n", options.sweep.c_str(), point.label.c_str());
    for (std::size_t k = 0; k < configs.size() && k < names.size(); ++k) {
      frameMs[k].push_back(percentile(m.series[k].frameMs, 0.5));
      std::printf("  %-28s frame %8.2f ms", configs[k].name.c_str(), frameMs[k].back());
      for (std::size_t pass = 0; pass < kPassCount; ++pass) {
        const bool has = !m.series[k].passMs[pass].empty();
        passMs[k][pass].push_back(has ? percentile(m.series[k].passMs[pass], 0.5) : -1.0);
        if (has) std::printf("  %s %.2f", toString(static_cast<Pass>(pass)), passMs[k][pass].back());
      }
      const std::optional<double> hits = lampHitRate(configs[k], m.series[k]);
      lampHits[k].push_back(hits.value_or(-1.0));
      if (hits) std::printf("  lamp hits %.1f%%", 100.0 * *hits);
      std::printf("\n");
    }
  }
  return series;
}

// The JSON's configurations and a plot of each beside it.
nlohmann::ordered_json sweepConfigsJson(const SweepSeries& series, const BenchCommandOptions& options,
                                        const std::filesystem::path& jsonPath) {
  const auto& [labels, names, frameMs, passMs, lampHits] = series;
  nlohmann::ordered_json configs = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < names.size(); ++k) {
    nlohmann::ordered_json c;
    c["name"] = names[k];
    c["frame_ms"] = frameMs[k];
    if (std::any_of(lampHits[k].begin(), lampHits[k].end(), [](double v) { return v >= 0.0; })) c["lamp_cache_hit_rate"] = lampHits[k];
    std::vector<PlotSeries> plot = {{"frame (wall)", frameMs[k]}};
    for (std::size_t pass = 0; pass < kPassCount; ++pass) {
      if (std::all_of(passMs[k][pass].begin(), passMs[k][pass].end(), [](double v) { return v < 0.0; })) continue;
      c["passes"][toString(static_cast<Pass>(pass))] = passMs[k][pass];
      plot.push_back({toString(static_cast<Pass>(pass)), passMs[k][pass]});
    }
    std::string stem = names[k];
    for (char& ch : stem)
      if (ch == '@' || ch == '/' || ch == ' ' || ch == '(' || ch == ')') ch = '-';
    const std::filesystem::path svg = jsonPath.parent_path() / (jsonPath.stem().string() + "_" + stem + ".svg");
    writeLinePlot(svg.string(), {names[k] + ": median ms per pass", options.sweep, "ms", labels, plot});
    c["plot"] = svg.filename().string();
    configs.push_back(std::move(c));
  }
  return configs;
}

// --sweep: the configurations' per-pass medians against triangles, image size or map size.
int runSweep(const BenchCommandOptions& options) {
  HeadlessContext context;
  std::vector<SweepPoint> points = sweepPoints(options);
  const SweepSeries series = measureSweep(points, options);
  nlohmann::ordered_json root;
  root["sweep"] = options.sweep;
  root["renderer"] = context.info().renderer;
  root["values"] = series.labels;
  const std::filesystem::path jsonPath = options.json.empty() ? std::filesystem::path("out/bench/sweep_" + options.sweep + ".json")
                                                              : std::filesystem::path(options.json);
  if (jsonPath.has_parent_path()) std::filesystem::create_directories(jsonPath.parent_path());
  root["configs"] = sweepConfigsJson(series, options, jsonPath);
  writeFileAtomically(jsonPath.string(), root.dump(2) + "\n");
  std::printf("wrote %s and %zu plot%s beside it\n", jsonPath.string().c_str(), series.names.size(),
              series.names.size() == 1 ? "" : "s");
  return kExitOk;
}

// One configuration's numbers: what the table prints and the JSON holds.
struct ConfigStats {
  const Config* config = nullptr;
  double frameP50 = 0.0, frameP95 = 0.0, cpuP50 = 0.0, cpuP95 = 0.0;
  double ratio = 1.0;           // median of the per-frame ratios to the first configuration
  std::vector<double> paired;   // those ratios
  std::array<std::optional<std::pair<double, double>>, kPassCount> passes;  // median, p95
  std::uint64_t framesUntimed = 0;
  std::optional<double> lampCacheHitRate;  // cached lamp configurations: slots that started from the cache
};


std::vector<ConfigStats> summarize(const std::vector<Config>& configs, const Measurement& m) {
  std::vector<ConfigStats> stats;
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const Series& s = m.series[k];
    ConfigStats c;
    c.config = &configs[k];
    for (std::size_t i = 0; i < s.frameMs.size() && i < m.series[0].frameMs.size(); ++i)
      c.paired.push_back(s.frameMs[i] / m.series[0].frameMs[i]);
    c.frameP50 = percentile(s.frameMs, 0.5);
    c.frameP95 = percentile(s.frameMs, 0.95);
    c.cpuP50 = percentile(s.cpuMs, 0.5);
    c.cpuP95 = percentile(s.cpuMs, 0.95);
    c.ratio = percentile(c.paired, 0.5);
    for (std::size_t pass = 0; pass < kPassCount; ++pass)
      if (!s.passMs[pass].empty()) c.passes[pass] = {percentile(s.passMs[pass], 0.5), percentile(s.passMs[pass], 0.95)};
    c.framesUntimed = m.renderers[k]->timers().framesUntimed();
    c.lampCacheHitRate = lampHitRate(configs[k], s);
    stats.push_back(std::move(c));
  }
  return stats;
}

void printTable(const std::vector<ConfigStats>& stats) {
  int width = 34;  // the name column: the longest name's (a pairing's "LIGHT + LAMPS" is long)
  for (const ConfigStats& c : stats) width = std::max(width, static_cast<int>(c.config->name.size()));
  std::printf("%-*s %9s %9s %8s %7s", width, "configuration", "frame p50", "frame p95", "fps", "ratio");
  for (std::size_t pass = 0; pass < kPassCount; ++pass) std::printf(" %10s", toString(static_cast<Pass>(pass)));
  const bool hits = std::any_of(stats.begin(), stats.end(), [](const ConfigStats& c) { return c.lampCacheHitRate.has_value(); });
  if (hits) std::printf(" %10s", "lamp hits");
  std::printf("\n");
  for (const ConfigStats& c : stats) {
    std::printf("%-*s %8.2fms %8.2fms %8.1f %7.3f", width, c.config->name.c_str(), c.frameP50, c.frameP95,
                c.frameP50 > 0 ? 1000.0 / c.frameP50 : 0.0, c.ratio);
    for (const auto& pass : c.passes)
      if (pass) std::printf(" %8.3fms", pass->first);
      else std::printf(" %10s", "-");
    if (c.lampCacheHitRate) std::printf(" %9.1f%%", 100.0 * *c.lampCacheHitRate);
    else if (hits) std::printf(" %10s", "-");
    std::printf("\n");
  }
}

nlohmann::ordered_json configJson(const ConfigStats& c, const Series& series) {
  const RenderSettings& settings = c.config->settings;
  nlohmann::ordered_json j;
  j["name"] = c.config->name;
  j["technique"] = toString(settings.fit.technique);
  j["shadow_res"] = settings.fit.shadowResolution;
  j["partitions"] = settings.fit.partitions;  // a point light's per cube face
  j["layers"] = settings.fit.layerCount();
  j["caster_pass"] = toString(settings.casterPass);
  j["keep_test"] = toString(settings.fit.research.keepTest);  // what fit-shadowed's keep test read (others: unused)
  j["keep_plane"] = toString(settings.fit.research.keepPlane);
  j["stabilize"] = toString(settings.fit.stabilize);
  j["warp"] = warpsFit(settings.fit);
  j["frame_ms"] = {{"median", c.frameP50}, {"p95", c.frameP95}};
  j["cpu_ms"] = {{"median", c.cpuP50}, {"p95", c.cpuP95}};
  j["fps"] = c.frameP50 > 0 ? 1000.0 / c.frameP50 : 0.0;
  j["ratio_to_first"] = c.ratio;
  j["passes"] = nlohmann::ordered_json::object();
  for (std::size_t pass = 0; pass < kPassCount; ++pass)
    if (c.passes[pass])
      j["passes"][toString(static_cast<Pass>(pass))] = {{"median", c.passes[pass]->first}, {"p95", c.passes[pass]->second}};
  j["per_frame"] = {{"frame_ms", series.frameMs}, {"ratio_to_first", c.paired}};
  j["frames_untimed"] = c.framesUntimed;
  if (settings.lamps.rule != LampShadowRule::None || settings.lamps.cache) {
    j["lamp_shadows"] = toString(settings.lamps);
    j["lamp_slots_filled"] = series.lampSlotsFilled;
    if (c.lampCacheHitRate) j["lamp_cache_hit_rate"] = *c.lampCacheHitRate;
  }
  return j;
}

// Reduction efficiency: bytes the reduction reads over its GPU time, against a copy of the same
// texture (the reduce+fit pass includes the fit dispatch), for the first configuration that
// reduces on the GPU; null when none does.
nlohmann::ordered_json reductionEfficiency(const std::vector<ConfigStats>& stats, const Measurement& m,
                                           const BenchCommandOptions& options) {
  for (std::size_t k = 0; k < stats.size(); ++k) {
    const Renderer& renderer = *m.renderers[k];
    const LightFitSettings& fit = renderer.settings().fit;
    const auto& reduce = stats[k].passes[static_cast<std::size_t>(Pass::Reduce)];
    if (!analysesView(renderer.fitter().settings()) || fit.research.reduction == Reduction::Cpu || !reduce) continue;
    const bool control = fit.research.source == ControlSource::ControlTexture;
    const double bytes = static_cast<double>(options.width) * options.height * (control ? 16.0 : 4.0);
    const double reduceMs = reduce->first;
    const double copyMs = copyMilliseconds(control ? renderer.controlTexture() : renderer.cameraDepthTexture(),
                                           control ? GL_RGBA32F : GL_DEPTH_COMPONENT32F, options.width, options.height);
    const double reduceGBs = bytes / (reduceMs * 1e6), copyGBs = bytes / (copyMs * 1e6);
    std::printf("reduction (%s, %s): %.1f MB read in %.3f ms = %.2f GB/s; copy of the same texture %.3f ms = %.2f GB/s; "
                "ratio %.2f\n",
                stats[k].config->name.c_str(), control ? "control texture" : "depth", bytes / 1e6, reduceMs, reduceGBs,
                copyMs, copyGBs, reduceGBs / copyGBs);
    return {{"config", stats[k].config->name}, {"bytes", bytes}, {"reduce_ms", reduceMs}, {"reduce_gb_per_s", reduceGBs},
            {"copy_ms", copyMs}, {"copy_gb_per_s", copyGBs}, {"ratio", reduceGBs / copyGBs}};
  }
  return nullptr;
}

int runBench(const BenchCommandOptions& options) {
  if (!options.json.empty()) requireWritableFile(options.json);  // before the long run, not after it
  if (!options.sweep.empty()) return runSweep(options);
  const std::vector<Config> configs = makeConfigs(options);
  const Scene scene = options.makeScene();
  std::uint64_t bytes = 0, textureBytes = 0;  // every configuration's renderer lives through the whole run
  for (const Config& c : configs) {
    bytes += rendererBytes(c.settings) + lampShadowBytes(scene, c.settings);
    textureBytes += rendererTextureBytes(c.settings) + lampShadowBytes(scene, c.settings);
  }
  const std::string what = std::to_string(configs.size()) + " configurations";
  requireMemory("bench", bytes + sceneBytes(scene, static_cast<int>(configs.size()), false), what + ", " + sceneWhat(scene));
  std::vector<TechniqueSpec> measured;
  for (const Config& c : configs) {
    TechniqueSpec spec;
    spec.name = c.name;
    spec.technique = c.settings.fit.technique;
    spec.partitions = c.settings.fit.partitions;
    measured.push_back(spec);
  }
  warnIgnoredOptions(options, scene, measured);
  HeadlessContext context;
  requireGpuMemory("bench", textureBytes, what);
  const Measurement measurement = measure(scene, configs, options);
  const std::vector<ConfigStats> stats = summarize(configs, measurement);
  printTable(stats);

  nlohmann::ordered_json root;
  root["scene"] = scene.name;
  root["light"] = options.light;
  root["size"] = {options.width, options.height};
  root["frames"] = options.frameTimes().size();
  root["warmup"] = options.warmup;
  root["renderer"] = context.info().renderer;
  root["gl_version"] = context.info().version;
  root["configs"] = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < stats.size(); ++k) root["configs"].push_back(configJson(stats[k], measurement.series[k]));
  if (nlohmann::ordered_json efficiency = reductionEfficiency(stats, measurement, options); !efficiency.is_null())
    root["reduction_efficiency"] = std::move(efficiency);
  if (!options.json.empty()) {
    writeFileAtomically(options.json, root.dump(2) + "\n");
    std::printf("wrote %s\n", options.json.c_str());
  }
  return kExitOk;
}

}  // namespace

CommandRunner addBenchCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand("bench", "Time every pass of several configurations, alternating frame by frame");
  auto options = std::make_shared<BenchCommandOptions>();
  options->frames = 24;  // the whole camera path at one frame per second
  options->fps = 1.0;
  addSceneOptions(*command, *options);
  command
      ->add_option_function<std::string>(
          "--techniques",
          [options](const std::string& value) {
            try {
              parseTechniqueList(value);
            } catch (const std::invalid_argument& e) {
              throw CLI::ValidationError("--techniques", e.what());
            }
            options->techniques = value;
            options->lightTechniquesGiven = true;
          },
          "The main light's techniques, comma-separated TECH@[Kx]RES[/FILTER][+FLAG...] (as compare)")
      ->default_str(options->techniques);
  addLampTechniquesOption(*command, options->lampSpecs);
  command->add_option("--table", options->table, "A preset: 3-1 (basic, fit-visible, fit-shadowed, fit-shadowed with the nine-fetch keep test, fit-counted) or 4-1 (rectangle off, CPU, GPU)")
      ->check(CLI::IsMember({"3-1", "4-1"}));
  addShadowResOption(*command, options->shadowResolution)->description("Shadow map size for the --table presets");
  command->add_option("--warmup", options->warmup, "Frames rendered before timing starts")
      ->check(integerRange(0, 1000))
      ->capture_default_str();
  command->add_option("--json", options->json, "Write the results as JSON to this file")->check(nonEmptyPath());
  command->add_option("--sweep", options->sweep,
                      "Scale one dimension: triangles (copies 1..22: ~50k to ~1M), size (720p, 1080p, 2160p) or "
                      "shadow-res (1024^2..8192^2) or lights (--lights 1, 4, 16, 64 on the default scene); writes JSON (--json, default out/bench/sweep_KIND.json) and an "
                      "SVG plot per configuration")
      ->check(CLI::IsMember({"triangles", "size", "shadow-res", "lights"}));
  command->parse_complete_callback([options]() {
    const bool lampPeers = options->table.empty() && !options->lampSpecs.empty() && !options->lightTechniquesGiven;
    if (!options->table.empty() && !options->lampSpecs.empty())
      throw CLI::ValidationError("--table", "the thesis' tables time the main light; drop --lamp-techniques");
    if (options->sweep == "lights" && options->lamps != 0)
      throw CLI::ValidationError("--sweep", "lights sets --lights itself (1, 4, 16, 64); drop --lights");
    if (options->sweep == "lights" && options->scene != "default")
      throw CLI::ValidationError("--sweep", "lights sets the default scene's --lights, not " + options->scene + "'s");
    if (options->sweep == "shadow-res" && !options->lampSpecs.empty())
      throw CLI::ValidationError("--sweep", "shadow-res scales the main light's techniques; the lamps' entries name their own sizes (drop --lamp-techniques)");
    if (lampPeers) return;
    if (options->table.empty())
      checkLayersServable(parseTechniqueList(options->techniques), options->fit, options->lightType());
  });
  return [options]() { return runBench(*options); };
}

}  // namespace shadowfit::cli
