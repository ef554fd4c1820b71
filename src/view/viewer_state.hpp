// What the viewer's frame loop, its input handling and its panel share: the settings being
// edited, the animation clock, the camera and sun, which overlays are on, and the measurements
// the panel shows. Plain state, no window and no GL.
#pragma once

#include "reference/shadow_metrics.hpp"
#include "render/pass_timers.hpp"
#include "render/renderer.hpp"
#include "view/camera_controller.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <optional>
#include <vector>

namespace shadowfit {

inline constexpr std::array<int, 5> kViewerShadowResolutions = {256, 512, 1024, 2048, 4096};
inline constexpr std::array<FitTechnique, 5> kViewerTechniques = {FitTechnique::SceneBounds, FitTechnique::VisiblePixels,
                                                                 FitTechnique::ShadowedPixels, FitTechnique::Cascades,
                                                                 FitTechnique::CountedPixels};
inline constexpr std::array<int, 5> kViewerLayerCounts = {1, 2, 4, 6, 8};  // a point light's per face: 1, 2, 4
inline constexpr std::size_t kViewerGraphFrames = 180;

enum class OverlayMode { None, TexelDensity, Partition, Error };

// The index of `value` in `values` (0 when absent).
template <typename T, std::size_t N>
std::size_t indexOf(const std::array<T, N>& values, const T& value) {
  return static_cast<std::size_t>(std::find(values.begin(), values.end(), value) - values.begin()) % N;
}

struct ViewerState {
  RenderSettings settings;
  bool dirty = true;  // the renderer must be rebuilt for `settings`

  double time = 0.0;
  bool playing = true;
  float speed = 1.0f;
  CameraController camera;
  float sunAzimuth = 0.0f, sunElevation = 0.5f;  // radians
  glm::vec3 lampPosition{0.0f, 3.0f, 0.0f};        // the point light (right drag, or the panel)
  int lampCount = -1;       // the scene's spot and point lights shaded: the first N of them (-1: all)
  int lampsAvailable = 0;   // the scene's spot and point lights

  bool panel = true;
  bool gpuTimers = true;
  OverlayMode overlay = OverlayMode::None;
  bool errorRequested = false;
  bool quit = false;

  // Measured, for the panel.
  std::deque<float> frameMs;
  std::array<double, kPassCount> passMs{};  // smoothed
  std::array<bool, kPassCount> passSeen{};
  std::optional<ShadowMetrics> errorMetrics;
  std::optional<std::vector<LightLayer>> layers;  // a frame or two late (LightFitter::recentLayers)

  void setTechnique(FitTechnique t) {
    if (settings.fit.technique != t) settings.fit.technique = t, dirty = true;
    // The scene fit has one layer; cascades start at four.
    if (t == FitTechnique::SceneBounds) settings.fit.partitions = 1;
    else if (settings.fit.partitions == 1 && t == FitTechnique::Cascades) settings.fit.partitions = 4;
    servePointLight();
  }
  // Smooth characters: flat cage -> 4 -> 16 -> pixel -> flat (another level steps to 16 from below
  // it, to pixel from 16 up; pixel:T to flat).
  void cycleTessellation() {
    Tessellation& t = settings.tessellation;
    if (t.mode == Tessellation::Mode::Flat) t = *parseTessellation("4");
    else if (t.mode == Tessellation::Mode::Fixed && t.level < 16) t = *parseTessellation("16");
    else if (t.mode == Tessellation::Mode::Fixed) t = *parseTessellation("pixel");
    else t = *parseTessellation("flat");
    dirty = true;
  }
  void setLight(LightType light) {
    if (settings.fit.light != light) settings.fit.light = light, dirty = true;
    servePointLight();
  }
  // A point light's six faces serve basic, fit-visible and fit-shadowed, reduced from the camera
  // depth on the GPU, cast per layer, with at most kMaxLayersPerFace layers a face (the renderer
  // makes the set six faces of them): other choices move to fit-shadowed.
  void servePointLight() {
    if (settings.fit.light != LightType::Point) return;
    LightFitSettings& f = settings.fit;
    if (f.technique == FitTechnique::Cascades || f.technique == FitTechnique::CountedPixels)
      f.technique = FitTechnique::ShadowedPixels;
    f.research.source = ControlSource::CameraDepth;
    if (f.research.reduction == Reduction::Cpu) f.research.reduction = Reduction::GpuMultiGroup;
    f.research.outside = OutsideFit::Lit;
    if (f.partitions > kMaxLayersPerFace) f.partitions = 1;
    if (settings.casterPass == CasterDrawing::Culled) settings.casterPass = CasterDrawing::PerLayer;
  }
  void setLayers(int count) {
    // A point light's per face: past kMaxLayersPerFace the cycle wraps (to 1 going up, 4 going down).
    if (settings.fit.light == LightType::Point && count > kMaxLayersPerFace)
      count = settings.fit.partitions == kMaxLayersPerFace ? 1 : kMaxLayersPerFace;
    if (settings.fit.technique == FitTechnique::SceneBounds) count = 1;
    if (settings.fit.partitions != count) settings.fit.partitions = count, dirty = true;
  }
  // The lamps' shadows (--lights N of the default scene, a scene file's lamps): taken when
  // findProblem() finds nothing wrong with them, else left as they are (false).
  bool setLampShadows(const LampShadowSettings& lamps) {
    if (findProblem(lamps)) return false;
    settings.lamps = lamps, dirty = true;
    return true;
  }
  // The first `count` of the scene's lamps shaded (clamped to 0..lampsAvailable).
  void setLampCount(int count) {
    const int clamped = std::clamp(count, 0, lampsAvailable);
    if (clamped != (lampCount < 0 ? lampsAvailable : lampCount)) dirty = true;
    lampCount = clamped;
  }
  // The scene's lights with the first lampCount of its spot and point lights (all for -1).
  std::vector<Light> shadedLights(const std::vector<Light>& sceneLights) const {
    std::vector<Light> kept;
    int lamps = 0;
    for (const Light& light : sceneLights)
      if (light.type == LightType::Sun || lampCount < 0 || lamps++ < lampCount) kept.push_back(light);
    return kept;
  }
  // The lamps' rule: none -> per-light -> atlas -> fit-atlas -> fit-atlas +shadowed -> none, each
  // at its usual size (per-light 1024, the atlases 8192), the cache and the filter kept.
  void cycleLampRule() {
    LampShadowSettings next = settings.lamps;
    const bool fitted = next.rule == LampShadowRule::FitAtlas;
    if (fitted && !next.keepShadowed) {
      next.keepShadowed = true;
    } else {
      next.keepShadowed = false;
      next.rule = fitted ? LampShadowRule::None
                  : next.rule == LampShadowRule::None ? LampShadowRule::PerLight
                  : next.rule == LampShadowRule::PerLight ? LampShadowRule::QuadrantAtlas : LampShadowRule::FitAtlas;
      next.resolution = next.rule == LampShadowRule::PerLight ? 1024 : 8192;
    }
    next.holdStill = next.rule == LampShadowRule::FitAtlas && next.cache;
    setLampShadows(next);
  }
  // The way the sun's light travels, from its azimuth and elevation.
  glm::vec3 sunDirection() const {
    const glm::vec3 toSun(std::cos(sunElevation) * std::sin(sunAzimuth), std::sin(sunElevation),
                          std::cos(sunElevation) * std::cos(sunAzimuth));
    return -toSun;
  }
};

}  // namespace shadowfit
