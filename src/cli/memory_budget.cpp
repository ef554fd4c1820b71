#include "cli/memory_budget.hpp"

#include "cli/cli_common.hpp"
#include "gl/gl_debug.hpp"
#include "lamps/lamp_coarse.hpp"
#include "reference/ray_scene.hpp"
#include "util/log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace shadowfit::cli {
namespace {

std::uint64_t pixels(int width, int height) {
  return static_cast<std::uint64_t>(std::max(width, 0)) * static_cast<std::uint64_t>(std::max(height, 0));
}

std::uint64_t shadowSetBytes(const LightFitSettings& fit) {
  const std::uint64_t side = static_cast<std::uint64_t>(std::max(fit.shadowResolution, 0));
  return side * side * static_cast<std::uint64_t>(std::max(fit.layerCount(), 1)) * 4;  // DEPTH_COMPONENT32F
}

std::uint64_t coarseBytes(const LightFitSettings& fit) {
  if (fit.technique != FitTechnique::ShadowedPixels && fit.technique != FitTechnique::CountedPixels) return 0;
  const double side = fit.shadowResolution * std::sqrt(static_cast<double>(std::max(fit.layerCount(), 1))) /
                      std::max(fit.research.coarseDivisor, 1);
  const auto texels = static_cast<std::uint64_t>(side * side);
  return texels * 4 * 4;  // S' (or the caster grid, twice as wide), its minimum and scratch maps
}

std::string gib(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", static_cast<double>(bytes) / static_cast<double>(1ull << 30));
  return text;
}

}  // namespace

std::uint64_t rendererTextureBytes(const RenderSettings& s) {
  const std::uint64_t camera = pixels(s.width, s.height) * (4 + 4 + 16);  // colour, depth, control
  return shadowSetBytes(s.fit) + coarseBytes(s.fit) + camera;
}

std::uint64_t rendererBytes(const RenderSettings& s) {
  return rendererTextureBytes(s) + pixels(s.width, s.height) * 4;  // and the read-back
}

std::uint64_t compareTextureBytesPerTechnique(const RenderSettings& s) {
  const std::uint64_t metricsTargets = pixels(s.width, s.height) * (5 * 16 + 4);  // five RGBA32F targets and depth
  const std::uint64_t kept = shadowSetBytes(s.fit) + coarseBytes(s.fit);         // the previous frame's maps
  return rendererTextureBytes(s) + metricsTargets + kept;
}

std::uint64_t compareBytesPerTechnique(const RenderSettings& s, int stretchFrames, int shrink) {
  const std::uint64_t px = pixels(s.width, s.height);
  const std::uint64_t samples = px * 5 * 16;  // one frame's PixelSamples
  const std::uint64_t images = px * 4;
  const std::uint64_t small = pixels(s.width / std::max(shrink, 1), s.height / std::max(shrink, 1)) * 4;
  // The textures, the renderer's read-back, the staging, this frame's, the previous and the worst
  // frame's samples and images, and the stretch's error maps (the current window and the best).
  return compareTextureBytesPerTechnique(s) + px * 4 + 4 * samples + 3 * images +
         2 * static_cast<std::uint64_t>(std::max(stretchFrames, 1)) * small;
}

std::uint64_t lampShadowBytes(const Scene& scene, const RenderSettings& settings) {
  // DEPTH_COMPONENT32F, its twin of static depth when cached, and fit-atlas +shadowed's coarse S'.
  const std::vector<Light> lamps = shadedLamps(scene.lights);
  const auto coarseSide = static_cast<std::uint64_t>(lampCoarseSide(lamps.size()));
  const std::uint64_t coarse = settings.lamps.keepShadowed && !lamps.empty() ? coarseSide * coarseSide : 0;
  return 4 * (static_cast<std::uint64_t>(lampShadowTexels(lamps, settings.lamps)) * (settings.lamps.cache ? 2 : 1) + coarse);
}

std::uint64_t sceneBytes(const Scene& scene, int renderers, bool traced) {
  // Measured on a 250k-quad cage (render and compare, llvmpipe): each renderer's patch buffers
  // take ~4 KB per cage quad, the stencils built for them ~9 KB more while it starts. An instance
  // (a scene JSON naming a model again) costs ~9 KB over all (compare of one box model named 1000
  // times peaked 8.4 MiB above it named once: the GPU's per-instance data, Embree's instance).
  // The rasterizer's bins grow with the triangles drawn, instances included, to a bound (llvmpipe:
  // a 16k-triangle model named once, 500 and 1000 times peaked at 136, 199 and 199 MiB).
  constexpr std::uint64_t kPatchBytesPerQuad = 4096, kPatchBuildBytesPerQuad = 9216, kBytesPerInstance = 9216;
  constexpr std::uint64_t kBinBytesPerTriangle = 8, kMaxBinBytes = std::uint64_t{64} << 20;
  std::uint64_t buffers = 0, instances = 0;
  for (const StaticMeshSet& set : scene.staticMeshes) {
    buffers += set.mesh.vertices.size() * sizeof(StaticVertex) + set.mesh.indices.size() * sizeof(std::uint32_t);
    instances += set.worldFromModel.size();
  }
  const std::uint64_t bins = std::min<std::uint64_t>(scene.triangleCount() * kBinBytesPerTriangle, kMaxBinBytes);  // one context
  for (const Character& c : scene.characters)
    buffers += c.mesh.vertices.size() * sizeof(SkinnedVertex) + c.mesh.indices.size() * sizeof(std::uint32_t);
  // Each renderer's copy of every texture with its mipmaps (4/3 of level 0): a scene JSON naming a
  // textured model many times shares the images, but a large one weighs more than its triangles.
  for (const TextureImage& t : scene.textures) buffers += t.rgba.size() * 4 / 3;
  const std::uint64_t quads = scene.cageQuadCount();
  const std::uint64_t perRenderer = buffers + quads * kPatchBytesPerQuad;
  return static_cast<std::uint64_t>(std::max(renderers, 1)) * perRenderer + quads * kPatchBuildBytesPerQuad +
         instances * kBytesPerInstance + bins + (traced ? rayTracingBytesEstimate(scene) : 0);
}

std::string sceneWhat(const Scene& scene) {
  const std::size_t quads = scene.cageQuadCount();
  const std::size_t lamps = shadedLamps(scene.lights).size();
  return "'" + scene.name + "': " + std::to_string(scene.triangleCount()) + " triangles" +
         (quads ? ", " + std::to_string(quads) + " cage quads" : "") + (lamps ? ", " + std::to_string(lamps) + " lamps" : "");
}

std::string lampWhat(const Scene& scene, const RenderSettings& settings) {
  const std::vector<Light> lamps = shadedLamps(scene.lights);
  if (lamps.empty() || settings.lamps.rule == LampShadowRule::None) return "";
  return ", lamps " + toString(settings.lamps) + " (" + gib(lampShadowBytes(scene, settings)) + " GiB)";
}

// The bytes of a "KEY: N kB" line of a /proc file, or 0 when it cannot be read.
std::uint64_t procKibBytes(const char* file, const std::string& key) {
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string name;
    std::uint64_t kib = 0;
    if (words >> name >> kib && name == key) return kib * 1024;
  }
  return 0;
}

std::uint64_t availableMemoryBytes() { return procKibBytes("/proc/meminfo", "MemAvailable:"); }

std::uint64_t peakResidentBytes() { return procKibBytes("/proc/self/status", "VmHWM:"); }

void requireMemory(const std::string& command, std::uint64_t estimate, const std::string& what) {
  // What any run holds besides its own data: the llvmpipe context and its compiled programs, the
  // Embree device (measured: compare on a one-box scene peaks ~100 MiB above what it held and estimated).
  constexpr std::uint64_t kContextBytes = std::uint64_t{100} << 20;
  const std::uint64_t bytes = estimate + kContextBytes;
  const std::uint64_t available = availableMemoryBytes();
  log::info(command + ": memory estimate " + std::to_string(bytes >> 20) + " MiB beyond the " +
            std::to_string(peakResidentBytes() >> 20) + " MiB held (" + what + ")");
  if (available == 0 || bytes <= available) return;
  throw CommandError(command + " needs about " + gib(bytes) + " GiB of memory (" + what + "), but " + gib(available) +
                     " GiB is available; use a smaller --size, fewer techniques or smaller shadow maps");
}

std::string gpuMemoryProblem(const std::string& command, std::uint64_t textureBytes, std::uint64_t availableBytes,
                             const std::string& what) {
  if (availableBytes == 0 || textureBytes <= availableBytes) return {};
  return command + " needs about " + gib(textureBytes) + " GiB of GPU memory (" + what + "), but the GPU reports " +
         gib(availableBytes) + " GiB free; use a smaller --size, fewer techniques or smaller shadow maps";
}

void requireGpuMemory(const std::string& command, std::uint64_t textureBytes, const std::string& what) {
  const std::string problem = gpuMemoryProblem(command, textureBytes, gl::availableGpuMemoryBytes(), what);
  if (!problem.empty()) throw CommandError(problem);
}

}  // namespace shadowfit::cli
