// `shadowfit render`: a range of the animation to PNG files.
#include "cli/cli_common.hpp"
#include "cli/commands.hpp"
#include "cli/memory_budget.hpp"
#include "cli/option_use.hpp"
#include "util/atomic_file.hpp"
#include "report/image.hpp"

#include "gl/gl_context.hpp"

#include <epoxy/gl.h>
#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace shadowfit::cli {
namespace {

double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string withThousands(std::size_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

// One frame's layers as layers.json holds them (the engine example writes the same).
nlohmann::json layersJson(double time, const std::vector<LightLayer>& layers) {
  nlohmann::json out = {{"time", time}, {"layers", nlohmann::json::array()}};
  for (const LightLayer& layer : layers)
    out["layers"].push_back({{"used", layer.used},
                             {"fitted", layer.crop.fitted},
                             {"kept", layer.bounds.count},  // the camera pixels its box bounds
                             {"scale", {layer.crop.scale.x, layer.crop.scale.y, layer.crop.scale.z}},
                             {"bias", {layer.crop.bias.x, layer.crop.bias.y, layer.crop.bias.z}}});
  return out;
}

struct RenderCommandOptions : SceneOptions {
  TechniqueSpec technique;  // --technique
  bool gpuTimes = false;
  bool shadowSamples = false;
  bool patchTriangles = false;
  bool inset = false;
  std::string out = "out/render";
};

// What a run measured, summed over its frames.
struct RenderTally {
  double renderMs = 0.0, outputMs = 0.0;
  std::array<double, kPassCount> gpuMs{};
  std::array<int, kPassCount> gpuFrames{};
  std::array<double, kPassCount> patchTriangles{};
  double samplesPerTexel = 0.0;
  std::size_t frames = 0;

  // GPU means leave out frame 0: it pays for the driver's lazy shader compiles (and llvmpipe's
  // first query of a fresh context can report garbage).
  void addTimes(const std::vector<PassTimes>& arrived) {
    for (const PassTimes& t : arrived)
      for (std::size_t p = 0; t.frame > 0 && p < kPassCount; ++p)
        if (t.ms[p]) {
          gpuMs[p] += *t.ms[p];
          ++gpuFrames[p];
        }
  }
};

// Renders every frame to OUT/frame_NNNN.png and their layers to OUT/layers.json.
RenderTally renderFrames(Renderer& renderer, const RenderCommandOptions& options) {
  RenderTally tally;
  const RenderSettings& settings = renderer.settings();
  const double texels = static_cast<double>(settings.fit.shadowResolution) * settings.fit.shadowResolution *
                        static_cast<double>(renderer.fitter().layerCount());
  const std::vector<double> times = options.frameTimes();
  Progress progress(static_cast<int>(times.size()));
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t i = 0; i < times.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    renderer.render(times[i]);
    glFinish();
    tally.renderMs += millisecondsSince(start);
    const auto outputStart = std::chrono::steady_clock::now();
    frames.push_back(layersJson(times[i], probe::readLayers(renderer.fitter())));
    if (options.shadowSamples) tally.samplesPerTexel += static_cast<double>(renderer.lastShadowSamples()) / texels;
    for (std::size_t p = 0; p < kPassCount; ++p) tally.patchTriangles[p] += static_cast<double>(renderer.patchTriangles()[p]);
    char name[32];
    std::snprintf(name, sizeof(name), "frame_%04zu.png", i);
    writePng((std::filesystem::path(options.out) / name).string(), renderer.readColor());
    tally.outputMs += millisecondsSince(outputStart);
    tally.addTimes(renderer.timers().collect());
    progress.update(static_cast<int>(i + 1));
  }
  tally.addTimes(renderer.timers().drain());
  tally.frames = times.size();
  const std::filesystem::path layersPath = std::filesystem::path(options.out) / "layers.json";
  writeFileAtomically(layersPath.string(), nlohmann::json{{"frames", frames}}.dump(1) + "\n");
  return tally;
}

// The summary line (and the optional counts before it).
void printRenderSummary(const RenderTally& tally, const Renderer& renderer, const Scene& scene,
                        const RenderCommandOptions& options) {
  std::string gpu;
  for (std::size_t p = 0; p < kPassCount; ++p) {
    if (tally.gpuFrames[p] == 0 || p == static_cast<std::size_t>(Pass::Animate)) continue;
    char part[64];
    std::snprintf(part, sizeof(part), "%s%s %.1f", gpu.empty() ? "" : ", ", toString(static_cast<Pass>(p)),
                  tally.gpuMs[p] / tally.gpuFrames[p]);
    gpu += part;
  }
  const double n = static_cast<double>(tally.frames);
  if (options.shadowSamples)
    std::printf("shadow pass: %.2f depth samples written per shadow-map texel (mean of %zu frames)\n",
                tally.samplesPerTexel / n, tally.frames);
  if (options.patchTriangles) {
    std::string perPass;
    for (Pass p : {Pass::Coarse, Pass::PrePass, Pass::Shadow, Pass::Lamps, Pass::Shading}) {
      const double count = tally.patchTriangles[static_cast<std::size_t>(p)] / n;
      if (count == 0.0) continue;
      perPass += (perPass.empty() ? "" : ", ") + std::string(toString(p)) + " " + withThousands(static_cast<std::size_t>(count + 0.5));
    }
    std::printf("smooth patches (--tess %s, %d per pass): triangles per frame %s\n",
                toString(renderer.settings().tessellation).c_str(), renderer.patchCount(),
                perPass.empty() ? "none" : perPass.c_str());
  }
  std::printf("rendered %zu frame%s of '%s' (%s, %s light, %dx%d, shadow map %d^2 per layer, %s triangles) to %s: "
              "mean %.1f ms/frame render%s%s%s, %.1f ms/frame readback + PNG\n",
              tally.frames, tally.frames == 1 ? "" : "s", scene.name.c_str(), options.technique.text().c_str(),
              options.light.c_str(), options.width, options.height, options.technique.shadowResolution,
              withThousands(scene.triangleCount()).c_str(), options.out.c_str(), tally.renderMs / n,
              gpu.empty() ? "" : " (GPU ms after frame 0: ", gpu.c_str(), gpu.empty() ? "" : ")", tally.outputMs / n);
}

int runRender(const RenderCommandOptions& options) {
  RenderSettings settings = options.renderSettings(options.technique);
  settings.inset = options.inset;
  const std::uint64_t image = static_cast<std::uint64_t>(settings.width) * static_cast<std::uint64_t>(settings.height) * 4;
  const std::string what = std::to_string(settings.width) + "x" + std::to_string(settings.height) + ", " +
                           std::to_string(settings.fit.layerCount()) + " x " + std::to_string(settings.fit.shadowResolution) + "^2";
  requireWritableFolder(options.out);
  const Scene scene = options.makeScene();
  // The renderer, the read-back frame, its rows and the PNG, and the scene's buffers.
  requireMemory("render", rendererBytes(settings) + lampShadowBytes(scene, settings) + 3 * image + sceneBytes(scene, 1, false), what + lampWhat(scene, settings) + ", " + sceneWhat(scene));
  warnIgnoredOptions(options, scene, {options.technique});
  HeadlessContext context;
  requireGpuMemory("render", rendererTextureBytes(settings) + lampShadowBytes(scene, settings), what);
  Renderer renderer(scene, settings);
  renderer.timers().setEnabled(options.gpuTimes);
  renderer.setCountShadowSamples(options.shadowSamples);
  renderer.setCountPatchTriangles(options.patchTriangles);
  const RenderTally tally = renderFrames(renderer, options);
  printRenderSummary(tally, renderer, scene, options);
  return kExitOk;
}

}  // namespace

CommandRunner addRenderCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand(
      "render", "Render frames of the animation to PNG files (frame_NNNN.png) and each frame's fitted layers to layers.json");
  auto options = std::make_shared<RenderCommandOptions>();
  addSceneOptions(*command, *options);
  addTechniqueOption(*command, options->technique, *options, "basic@2048");
  addLampTechniqueOption(*command, *options);
  command->add_flag("--inset", options->inset, "Draw the shadow map's contents in the lower-left corner");
  command->add_flag("--shadow-samples", options->shadowSamples,
                    "Count the shadow pass's samples that pass the depth test, per shadow-map texel (a "
                    "query read back each frame: the depth writes the map's texels take)");
  command->add_flag("--patch-triangles", options->patchTriangles,
                    "Count the triangles the tessellator makes of the smooth characters' patches in each pass "
                    "(a query read back after each patch draw)");
  command->add_flag("--gpu-times", options->gpuTimes,
                    "Time every pass with GL queries and add the means to the summary (the queries can slow "
                    "llvmpipe's frames)");
  addOutOption(*command, options->out);
  return [options]() { return runRender(*options); };
}

}  // namespace shadowfit::cli
