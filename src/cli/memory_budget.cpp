#include "cli/memory_budget.hpp"

#include "cli/cli_common.hpp"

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
  return side * side * static_cast<std::uint64_t>(std::max(fit.partitions, 1)) * 4;  // DEPTH_COMPONENT32F
}

std::uint64_t coarseBytes(const LightFitSettings& fit) {
  if (fit.technique != FitTechnique::ShadowedPixels && fit.technique != FitTechnique::CountedPixels) return 0;
  const double side = fit.shadowResolution * std::sqrt(static_cast<double>(std::max(fit.partitions, 1))) /
                      std::max(fit.coarseDivisor, 1);
  const auto texels = static_cast<std::uint64_t>(side * side);
  return texels * 4 * 4;  // S' (or the caster grid, twice as wide), its minimum and scratch maps
}

std::string gib(std::uint64_t bytes) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", static_cast<double>(bytes) / static_cast<double>(1ull << 30));
  return text;
}

}  // namespace

std::uint64_t rendererBytes(const RenderSettings& s) {
  const std::uint64_t camera = pixels(s.width, s.height) * (4 + 4 + 16 + 4);  // colour, depth, control, read-back
  return shadowSetBytes(s.fit) + coarseBytes(s.fit) + camera;
}

std::uint64_t compareBytesPerTechnique(const RenderSettings& s, int stretchFrames, int shrink) {
  const std::uint64_t px = pixels(s.width, s.height);
  const std::uint64_t metricsTargets = px * (5 * 16 + 4);                  // five RGBA32F targets and depth
  const std::uint64_t kept = shadowSetBytes(s.fit) + coarseBytes(s.fit);  // the previous frame's maps
  const std::uint64_t samples = px * 5 * 16;                              // one frame's PixelSamples
  const std::uint64_t images = px * 4;
  const std::uint64_t small = pixels(s.width / std::max(shrink, 1), s.height / std::max(shrink, 1)) * 4;
  // Read-back staging, this frame's, the previous and the worst frame's samples and images, and
  // the stretch's error maps (the current window and the best).
  return rendererBytes(s) + metricsTargets + kept + 4 * samples + 3 * images +
         2 * static_cast<std::uint64_t>(std::max(stretchFrames, 1)) * small;
}

std::uint64_t availableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::string key;
    std::uint64_t kib = 0;
    if (words >> key >> kib && key == "MemAvailable:") return kib * 1024;
  }
  return 0;
}

void requireMemory(const std::string& command, std::uint64_t bytes, const std::string& what) {
  const std::uint64_t available = availableMemoryBytes();
  if (available == 0 || bytes <= available) return;
  throw CommandError(command + " needs about " + gib(bytes) + " GiB of memory (" + what + "), but " + gib(available) +
                     " GiB is available; use a smaller --size, fewer techniques or smaller shadow maps");
}

}  // namespace shadowfit::cli
