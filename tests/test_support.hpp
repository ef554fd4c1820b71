// Helpers the test suites share: one headless GL context per test process, sRGB decoding, and
// running the shadowfit executable.
#pragma once

#include "reference/ray_scene.hpp"
#include "reference/shadow_metrics.hpp"
#include "render/metrics_pass.hpp"
#include "render/renderer.hpp"

#include "gl/gl_context.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace shadowfit::test {

// Created on first use, kept for the life of the process.
HeadlessContext& glContext();

double srgbToLinear(std::uint8_t value);

// Renderer settings for a small test frame: the technique at w x h with a res^2 map (per layer).
RenderSettings smallFrame(FitTechnique technique, int width, int height, int shadowResolution);

// One frame's metrics-pass samples and the ray-traced truth for them.
struct TracedFrame {
  PixelSamples samples;
  std::vector<Truth> truth;
};

// A renderer, its metrics pass and the Embree scene, for tests that hold a frame against truth.
class TracedRenderer {
 public:
  TracedRenderer(const Scene& scene, const RenderSettings& settings);
  // Renders t, reads the metrics pass and traces the settings' light from every receiver.
  TracedFrame frame(double t);
  // The metrics of frames at `times`, averaged over them (averageOverFrames).
  ShadowMetrics measure(const std::vector<double>& times);
  Renderer& renderer() { return renderer_; }

 private:
  HeadlessContext& context_;  // first: the GL objects below need it current
  const Scene& scene_;
  Renderer renderer_;
  MetricsPass metrics_;
  RayScene rays_;
};

struct CommandResult {
  int exitCode = -1;
  std::string out;
  std::string err;
};

// Runs the shadowfit executable built alongside the tests with `arguments` (shell-quoted here),
// after `prefix` (e.g. {"xvfb-run", "-a"}, or {"env", "-u", "DISPLAY"}).
CommandResult runShadowfit(const std::vector<std::string>& arguments, const std::vector<std::string>& prefix = {});

// Runs the shadowfit executable with `arguments` (output discarded), sends it SIGINT after
// `seconds` and returns its exit status (-1 if it did not exit normally).
int runShadowfitInterrupted(const std::vector<std::string>& arguments, int seconds);

// A fresh empty folder under the system temp folder, removed when the process exits if every test
// passed (kept, and named on stderr, after a failure or with SHADOWFIT_KEEP_TEST_FILES=1).
std::string makeTempFolder(const std::string& stem);

std::vector<char> readFileBytes(const std::string& path);

// An RGBA32F texture's level 0 read back, bottom row first (GL's order).
std::vector<glm::vec4> readRgba32f(GLuint texture, int width, int height);

// A PNG (or any image stb_image reads) as 8-bit RGB, top row first; empty (width 0) if unreadable.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<unsigned char> pixels;
  const unsigned char* at(int x, int y) const {
    return &pixels[3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x))];
  }
};
RgbImage readRgb(const std::string& path);

}  // namespace shadowfit::test
