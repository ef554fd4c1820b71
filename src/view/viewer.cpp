// `shadowfit view`'s frame loop: the input (real or scripted) acting on the ViewerState, the
// renderer rebuilt when the settings change, the overlays (heat map, layers, error map against
// truth) and the frame drawn with the panel over it. The window is view/viewer_window.cpp, the
// panel view/viewer_panel.cpp.
#include "view/viewer.hpp"

#include "reference/ray_scene.hpp"
#include "reference/shadow_metrics.hpp"
#include "render/metrics_pass.hpp"
#include "report/metric_images.hpp"
#include "view/viewer_panel.hpp"
#include "view/viewer_state.hpp"
#include "view/viewer_window.hpp"
#include "util/log.hpp"

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <memory>
#include <optional>

namespace shadowfit {
namespace {

// An RGBA8 image shown over the frame (heat map, error map).
struct Overlay {
  gl::Texture texture;
  int width = 0, height = 0;

  void upload(const Image& image) {
    if (!texture || width != image.width || height != image.height) {
      texture = gl::createTexture(GL_TEXTURE_2D);
      glTextureStorage2D(texture.id(), 1, GL_RGBA8, image.width, image.height);
      glTextureParameteri(texture.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
      glTextureParameteri(texture.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
      width = image.width;
      height = image.height;
    }
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture.id(), 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  }
};

class Viewer final : public ViewerInput {
 public:
  Viewer(Scene scene, const ViewerOptions& options);
  ~Viewer() override;
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;
  ViewerSummary run();

  void onKey(int key, int action, int mods) override;
  void onMouseButton(int button, int action) override;
  void onCursor(const glm::vec2& position) override;
  void onScroll(float steps) override;

 private:
  void applyScript(long frame, std::vector<std::string>& screenshots);
  void advance(double wallSeconds, bool fixedStep, long frame);
  void rebuildIfNeeded(int width, int height);
  void collectPassTimes();
  void updateOverlay();

  Scene scene_;
  CameraPath scenePath_;  // the scene's own path (scene_'s is replaced by the orbit or fly camera)
  std::vector<Light> sceneLights_;  // the scene's own lights (scene_'s are the first lampCount lamps of them)
  ViewerOptions options_;
  ViewerState state_;
  // Declared before everything that holds GL objects, so the context outlives them.
  ViewerWindow window_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<MetricsPass> metrics_;
  std::unique_ptr<RayScene> rays_;
  Overlay overlay_;
  ViewerPanel panel_;
  int rendererWidth_ = 0, rendererHeight_ = 0;

  // Input state (real or scripted).
  glm::vec2 cursor_{0.0f};
  bool leftDown_ = false, rightDown_ = false;
  std::array<bool, GLFW_KEY_LAST + 1> held_{};
  bool scripted_ = false;  // handling a script's event
  std::size_t scriptNext_ = 0;
};

ViewerState initialState(const Scene& scene, const ViewerOptions& options) {
  ViewerState s;
  s.settings = options.render;
  s.time = options.startTime;
  const glm::vec3 d = -glm::normalize(scene.sun.wsDirection);  // toward the sun
  s.sunAzimuth = std::atan2(d.x, d.z);
  s.sunElevation = std::asin(std::clamp(d.y, -1.0f, 1.0f));
  s.lampPosition = scene.point.wsPosition;
  s.lampsAvailable = static_cast<int>(std::count_if(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.type != LightType::Sun; }));
  s.camera.startFrom(scene.cameraPath.evaluate(s.time));
  return s;
}

Viewer::Viewer(Scene scene, const ViewerOptions& options)
    : scene_(std::move(scene)),
      scenePath_(scene_.cameraPath),
      sceneLights_(scene_.lights),
      options_(options),
      state_(initialState(scene_, options)),
      window_(options.width, options.height, !(options.frames >= 0 || !options.script.empty()), *this) {}

Viewer::~Viewer() = default;

void Viewer::onKey(int key, int action, int mods) {
  if (key < 0 || key > GLFW_KEY_LAST) return;
  if (action == GLFW_RELEASE) held_[static_cast<std::size_t>(key)] = false;
  if (!scripted_ && ImGui::GetIO().WantCaptureKeyboard) return;
  if (action == GLFW_PRESS) held_[static_cast<std::size_t>(key)] = true;
  if (action != GLFW_PRESS) return;
  const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
  switch (key) {
    case GLFW_KEY_1: state_.setTechnique(kViewerTechniques[0]); break;
    case GLFW_KEY_2: state_.setTechnique(kViewerTechniques[1]); break;
    case GLFW_KEY_3: state_.setTechnique(kViewerTechniques[2]); break;
    case GLFW_KEY_4: state_.setTechnique(kViewerTechniques[3]); break;
    case GLFW_KEY_5: state_.setTechnique(kViewerTechniques[4]); break;
    case GLFW_KEY_K: {
      const std::size_t at = indexOf(kViewerLayerCounts, state_.settings.fit.partitions);
      state_.setLayers(kViewerLayerCounts[(at + (shift ? kViewerLayerCounts.size() - 1 : 1)) % kViewerLayerCounts.size()]);
      break;
    }
    case GLFW_KEY_P: state_.overlay = state_.overlay == OverlayMode::Partition ? OverlayMode::None : OverlayMode::Partition; break;
    case GLFW_KEY_F: {
      const std::vector<std::string> names = ShadowFilter::names();
      const auto at = static_cast<std::size_t>(std::find(names.begin(), names.end(), state_.settings.fit.filter.name()) - names.begin());
      state_.settings.fit.filter = *ShadowFilter::parse(names[(at + (shift ? names.size() - 1 : 1)) % names.size()]);
      state_.dirty = true;
      break;
    }
    case GLFW_KEY_R: {
      const std::size_t at = indexOf(kViewerShadowResolutions, state_.settings.fit.shadowResolution);
      state_.settings.fit.shadowResolution = kViewerShadowResolutions[(at + (shift ? kViewerShadowResolutions.size() - 1 : 1)) % kViewerShadowResolutions.size()];
      state_.dirty = true;
      break;
    }
    case GLFW_KEY_L:
      state_.setLight(state_.settings.fit.light == LightType::Sun    ? LightType::Spot
                      : state_.settings.fit.light == LightType::Spot ? LightType::Point
                                                                 : LightType::Sun);
      break;
    case GLFW_KEY_M: state_.cycleTessellation(); break;
    case GLFW_KEY_G: state_.cycleLampRule(); break;
    case GLFW_KEY_I: state_.settings.inset = !state_.settings.inset, state_.dirty = true; break;
    case GLFW_KEY_H: state_.overlay = state_.overlay == OverlayMode::TexelDensity ? OverlayMode::None : OverlayMode::TexelDensity; break;
    case GLFW_KEY_E:
      if (state_.overlay == OverlayMode::Error) state_.overlay = OverlayMode::None;
      else state_.errorRequested = true;
      break;
    case GLFW_KEY_T: state_.gpuTimers = !state_.gpuTimers; break;
    case GLFW_KEY_SPACE: state_.playing = !state_.playing; break;
    case GLFW_KEY_LEFT: state_.time = std::max(0.0, state_.time - 0.5); break;
    case GLFW_KEY_RIGHT: state_.time += 0.5; break;
    case GLFW_KEY_C: {
      const CameraPose now = scene_.cameraPath.evaluate(state_.time);
      state_.camera.mode = state_.camera.mode == CameraMode::Path ? CameraMode::Orbit
                     : state_.camera.mode == CameraMode::Orbit ? CameraMode::Fly : CameraMode::Path;
      if (state_.camera.mode == CameraMode::Orbit) state_.camera.startFrom(now);
      break;
    }
    case GLFW_KEY_TAB: state_.panel = !state_.panel; break;
    case GLFW_KEY_ESCAPE: state_.quit = true; break;
    default: break;
  }
}

void Viewer::onMouseButton(int button, int action) {
  const bool down = action == GLFW_PRESS;
  if (down && !scripted_ && ImGui::GetIO().WantCaptureMouse) return;
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    if (down && state_.camera.mode == CameraMode::Path) {  // dragging the view leaves the path for an orbit
      state_.camera.mode = CameraMode::Orbit;
      state_.camera.startFrom(scene_.cameraPath.evaluate(state_.time));
    }
    leftDown_ = down;
  }
  if (button == GLFW_MOUSE_BUTTON_RIGHT) rightDown_ = down;
}

void Viewer::onCursor(const glm::vec2& position) {
  const glm::vec2 delta = position - cursor_;
  cursor_ = position;
  if (leftDown_) state_.camera.drag(delta);
  if (rightDown_ && state_.settings.fit.light == LightType::Point) {
    // The lamp: horizontal drag moves it along the view's right, vertical drag raises or lowers it.
    const CameraPose pose = state_.camera.pose();
    const glm::vec3 forward = pose.wsTarget - pose.wsEye;
    const glm::vec3 right = glm::length(glm::vec2(forward.x, forward.z)) > 1e-6f
                                ? glm::normalize(glm::vec3(-forward.z, 0.0f, forward.x))
                                : glm::vec3(1.0f, 0.0f, 0.0f);
    state_.lampPosition += 0.02f * delta.x * right + glm::vec3(0.0f, -0.02f * delta.y, 0.0f);
  } else if (rightDown_) {  // the sun: horizontal drag turns it about the vertical, vertical drag raises it
    state_.sunAzimuth = std::remainder(state_.sunAzimuth + 0.01f * delta.x, 2.0f * glm::pi<float>());
    state_.sunElevation = std::clamp(state_.sunElevation - 0.01f * delta.y, 0.02f, 1.55f);
  }
}

void Viewer::onScroll(float steps) {
  if (!scripted_ && ImGui::GetIO().WantCaptureMouse) return;
  if (state_.camera.mode == CameraMode::Path) {
    state_.camera.mode = CameraMode::Orbit;
    state_.camera.startFrom(scene_.cameraPath.evaluate(state_.time));
  }
  state_.camera.scroll(steps);
}

void Viewer::applyScript(long frame, std::vector<std::string>& screenshots) {
  const std::vector<ScriptEvent>& script = options_.script;
  scripted_ = true;  // aimed at the view: the panel's capture of the real pointer does not apply
  for (; scriptNext_ < script.size() && script[scriptNext_].frame <= frame; ++scriptNext_) {
    const ScriptEvent& e = script[scriptNext_];
    switch (e.type) {
      case ScriptEvent::Type::Key: onKey(e.key, GLFW_PRESS, 0), onKey(e.key, GLFW_RELEASE, 0); break;
      case ScriptEvent::Type::KeyDown: onKey(e.key, GLFW_PRESS, 0); break;
      case ScriptEvent::Type::KeyUp: onKey(e.key, GLFW_RELEASE, 0); break;
      case ScriptEvent::Type::MouseDown: onCursor(e.position), onMouseButton(e.button, GLFW_PRESS); break;
      case ScriptEvent::Type::MouseMove: onCursor(e.position); break;
      case ScriptEvent::Type::MouseUp: onCursor(e.position), onMouseButton(e.button, GLFW_RELEASE); break;
      case ScriptEvent::Type::Scroll: onScroll(e.scroll); break;
      case ScriptEvent::Type::Screenshot: screenshots.push_back(e.file); break;
      case ScriptEvent::Type::Quit: state_.quit = true; break;
    }
  }
  scripted_ = false;
}

void Viewer::rebuildIfNeeded(int width, int height) {
  if (!state_.dirty && width == rendererWidth_ && height == rendererHeight_) return;
  // The panel's choices go through the core's rules before a fitter is made: one it cannot serve
  // is taken back (with the reason in the log) and the running renderer kept.
  LightFitSettings fit = state_.settings.fit;
  fit.light = state_.settings.fit.light;
  if (const std::optional<SettingsProblem> problem = findProblem(fit); problem && renderer_) {
    log::warn("viewer: " + problem->field + ": " + problem->message + "; keeping the previous settings");
    state_.settings = renderer_->settings();
    state_.dirty = false;
    return;
  }
  metrics_.reset();
  renderer_.reset();
  state_.settings.width = width;
  state_.settings.height = height;
  scene_.lights = state_.shadedLights(sceneLights_);
  renderer_ = std::make_unique<Renderer>(scene_, state_.settings);
  rendererWidth_ = width;
  rendererHeight_ = height;
  state_.dirty = false;
  state_.passSeen = {};
  if (state_.overlay == OverlayMode::Error) state_.overlay = OverlayMode::None;  // it showed the old settings
  state_.errorMetrics.reset();
}

void Viewer::updateOverlay() {
  if (state_.overlay != OverlayMode::TexelDensity && state_.overlay != OverlayMode::Partition && !state_.errorRequested) return;
  // The metrics pass (built on first use: most sessions never need it), once per frame.
  if (!metrics_) metrics_ = std::make_unique<MetricsPass>(*renderer_);
  if (!state_.errorRequested) {
    const PixelSamples samples = metrics_->run(false);  // no flips shown: no previous frame needed
    overlay_.upload(state_.overlay == OverlayMode::Partition ? partitionMap(samples, state_.settings.fit.layerCount())
                                                           : texelDensityMap(samples));
    return;
  }
  // Ray-traced truth for this frame and for the one a step before (the temporal flips, on the
  // same camera path): it costs far more than the frame. The renderer ends on this frame again.
  if (!rays_) rays_ = std::make_unique<RayScene>(scene_);
  const Light& light = scene_.light(state_.settings.fit.light);
  auto traced = [&](double t) {
    renderer_->render(t);
    PixelSamples samples = metrics_->run();
    rays_->update(renderer_->frame());
    std::vector<Truth> truth = rays_->traceShadows(samples, light);
    return std::pair{std::move(samples), std::move(truth)};
  };
  metrics_->forgetPrevious();
  const auto [before, beforeTruth] = traced(state_.time - options_.stepSeconds);
  const auto [samples, truth] = traced(state_.time);
  const std::vector<TemporalState> temporal = classifyTemporal(before, beforeTruth, samples, truth);
  overlay_.upload(errorMap(samples, truth, temporal));
  ShadowMetrics metrics = measureShadows(samples, truth);
  measureTemporalFlips(metrics, before, beforeTruth, samples, truth);
  state_.errorMetrics = metrics;
  state_.overlay = OverlayMode::Error;
  state_.errorRequested = false;
  state_.playing = false;  // the map belongs to this moment
}

// The clock and the camera: driven runs step 1/fps per frame, interactive ones follow the wall
// clock (at most 0.25 s a frame).
void Viewer::advance(double wallSeconds, bool fixedStep, long frame) {
  if (frame > 0) {
    state_.frameMs.push_back(static_cast<float>(1000.0 * wallSeconds));
    if (state_.frameMs.size() > kViewerGraphFrames) state_.frameMs.pop_front();
  }
  const double dt = fixedStep ? options_.stepSeconds : std::min(wallSeconds, 0.25);
  if (state_.playing && frame > 0) state_.time += dt * state_.speed;
  auto heldAxis = [this](int plus, int minus) {
    return (held_[static_cast<std::size_t>(plus)] ? 1.0f : 0.0f) - (held_[static_cast<std::size_t>(minus)] ? 1.0f : 0.0f);
  };
  state_.camera.move(glm::vec3(heldAxis(GLFW_KEY_W, GLFW_KEY_S), heldAxis(GLFW_KEY_D, GLFW_KEY_A), heldAxis(GLFW_KEY_Q, GLFW_KEY_Z)),
                     static_cast<float>(dt));
  scene_.cameraPath = state_.camera.mode == CameraMode::Path ? scenePath_ : CameraPath({CameraKey{0.0, state_.camera.pose()}});
  scene_.sun.wsDirection = state_.sunDirection();
  scene_.point.wsPosition = state_.lampPosition;
}

void Viewer::collectPassTimes() {
  for (const PassTimes& times : renderer_->timers().collect())
    for (std::size_t p = 0; times.frame > 0 && p < kPassCount; ++p)
      if (times.ms[p]) {
        state_.passMs[p] = state_.passSeen[p] ? 0.9 * state_.passMs[p] + 0.1 * *times.ms[p] : *times.ms[p];
        state_.passSeen[p] = true;
      }
}

ViewerSummary Viewer::run() {
  const bool fixedStep = options_.frames >= 0 || !options_.script.empty();
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  long frame = 0;
  for (; !window_.shouldClose() && !state_.quit; ++frame) {
    window_.pollEvents();
    std::vector<std::string> screenshots;
    applyScript(frame, screenshots);
    const auto now = std::chrono::steady_clock::now();
    advance(std::chrono::duration<double>(now - last).count(), fixedStep, frame);
    last = now;

    const glm::ivec2 size = window_.framebufferSize();
    if (size.x <= 0 || size.y <= 0) continue;  // minimised
    rebuildIfNeeded(size.x, size.y);
    renderer_->timers().setEnabled(state_.gpuTimers);
    renderer_->render(state_.time);
    collectPassTimes();
    panel_.prepare(*renderer_, state_);
    updateOverlay();

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, size.x, size.y);
    glBlitNamedFramebuffer(renderer_->colorFramebuffer(), 0, 0, 0, size.x, size.y, 0, 0, size.x, size.y,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
    window_.beginUi();
    if (state_.overlay != OverlayMode::None && overlay_.texture)
      ImGui::GetBackgroundDrawList()->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(overlay_.texture.id())),
                                               ImVec2(0, 0), ImGui::GetIO().DisplaySize);
    if (state_.panel) panel_.draw(state_, scene_, scenePath_, glm::ivec2(rendererWidth_, rendererHeight_));
    window_.endUi();

    // The last frame: --frames reached, Escape, a script's quit or the window closed.
    const bool lastFrame = (options_.frames >= 0 && frame + 1 >= options_.frames) || state_.quit || window_.shouldClose();
    for (const std::string& file : screenshots) window_.saveScreenshot(file, size.x, size.y);
    if (lastFrame && !options_.screenshot.empty()) window_.saveScreenshot(options_.screenshot, size.x, size.y);
    window_.swapBuffers();
    if (lastFrame) {
      ++frame;
      break;
    }
  }
  ViewerSummary summary;
  summary.frames = frame;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.meanFrameMs = frame > 0 ? 1000.0 * summary.seconds / static_cast<double>(frame) : 0.0;
  return summary;
}

}  // namespace

ViewerSummary runViewer(Scene scene, const ViewerOptions& options) {
  Viewer viewer(std::move(scene), options);
  return viewer.run();
}

}  // namespace shadowfit
