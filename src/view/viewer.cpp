#include "view/viewer.hpp"

#include "gl/shader_library.hpp"
#include "reference/ray_scene.hpp"
#include "reference/shadow_metrics.hpp"
#include "render/metrics_pass.hpp"
#include "report/metric_images.hpp"
#include "view/camera_controller.hpp"

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <deque>
#include <memory>
#include <numeric>
#include <optional>

namespace shadowfit {
namespace {

constexpr std::array<int, 5> kShadowResolutions = {256, 512, 1024, 2048, 4096};
constexpr std::array<FitTechnique, 4> kTechniques = {FitTechnique::SceneBounds, FitTechnique::VisiblePixels,
                                                     FitTechnique::ShadowedPixels, FitTechnique::Cascades};
constexpr std::array<int, 4> kPartitionCounts = {1, 2, 4, 8};
constexpr std::size_t kGraphFrames = 180;

std::string lastGlfwError;

template <typename T, std::size_t N>
std::size_t indexOf(const std::array<T, N>& values, const T& value) {
  return static_cast<std::size_t>(std::find(values.begin(), values.end(), value) - values.begin()) % N;
}

bool hasDisplay() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    const char* v = std::getenv(name);
    if (v && *v) return true;
  }
  return false;
}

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

enum class OverlayMode { None, TexelDensity, Partition, Error };

// A depth map drawn into a small RGBA8 texture for the panel (shaders/shadow_inset.frag): a plain
// 2D map (S') or layer 0 of a shadow-map set (basic's).
class DepthThumbnail {
 public:
  static constexpr int kSide = 128;
  DepthThumbnail() {
    const gl::ShaderLibrary shaders;
    program_ = shaders.build({{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shadow_inset.frag"}});
    single_ = shaders.build({{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shadow_inset.frag"}},
                            "#define SINGLE_MAP 1\n");
    texture_ = gl::createTexture(GL_TEXTURE_2D);
    glTextureStorage2D(texture_.id(), 1, GL_RGBA8, kSide, kSide);
    framebuffer_ = gl::createFramebuffer();
    glNamedFramebufferTexture(framebuffer_.id(), GL_COLOR_ATTACHMENT0, texture_.id(), 0);
    sampler_ = gl::createSampler();
    glSamplerParameteri(sampler_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler_.id(), GL_TEXTURE_COMPARE_MODE, GL_NONE);
    vertexArray_ = gl::createVertexArray();
  }
  void draw(GLuint depthTexture, bool singleMap) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
    glViewport(0, 0, kSide, kSide);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glBindTextureUnit(1, depthTexture);  // shadow_inset.frag's unit
    glBindSampler(1, sampler_.id());
    const GLuint program = singleMap ? single_.id() : program_.id();
    glUseProgram(program);
    glProgramUniform2f(program, 0, static_cast<float>(kSide), static_cast<float>(kSide));
    if (!singleMap) glProgramUniform1i(program, 1, 0);  // layer 0
    glBindVertexArray(vertexArray_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindSampler(1, 0);
  }
  GLuint texture() const { return texture_.id(); }

 private:
  gl::Program program_, single_;
  gl::Texture texture_;
  gl::Framebuffer framebuffer_;
  gl::Sampler sampler_;
  gl::VertexArray vertexArray_;
};

class Viewer {
 public:
  Viewer(Scene scene, const ViewerOptions& options);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;
  ViewerSummary run();

 private:
  static Viewer& of(GLFWwindow* w) { return *static_cast<Viewer*>(glfwGetWindowUserPointer(w)); }
  void onKey(int key, int action, int mods);
  void onMouseButton(int button, int action);
  void onCursor(const glm::vec2& position);
  void onScroll(float steps);
  void applyScript(long frame, std::vector<std::string>& screenshots);
  void setTechnique(FitTechnique t);
  void setPartitions(int count);
  void rebuildIfNeeded(int width, int height);
  void updateOverlay();
  void drawPanel();
  void drawLightView();
  void saveScreenshot(const std::string& path, int width, int height) const;
  glm::vec3 sunDirection() const;

  GLFWwindow* window_ = nullptr;
  Scene scene_;
  CameraPath scenePath_;
  ViewerOptions options_;
  RenderSettings settings_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<MetricsPass> metrics_;
  std::unique_ptr<RayScene> rays_;
  bool dirty_ = true;
  int rendererWidth_ = 0, rendererHeight_ = 0;

  CameraController camera_;
  double time_ = 0.0;
  bool playing_ = true;
  float speed_ = 1.0f;
  float sunAzimuth_ = 0.0f, sunElevation_ = 0.5f;  // radians
  bool panel_ = true;
  bool gpuTimers_ = true;
  OverlayMode overlayMode_ = OverlayMode::None;
  bool errorRequested_ = false;
  Overlay overlay_;
  std::optional<ShadowMetrics> errorMetrics_;
  std::optional<std::vector<LightLayer>> layers_;  // a frame or two late (recentLayers)
  std::unique_ptr<DepthThumbnail> thumbnail_;  // the scene fit's map (S' or basic's) for the light view
  bool thumbnailValid_ = false;

  // Input state (real or scripted).
  glm::vec2 cursor_{0.0f};
  bool leftDown_ = false, rightDown_ = false;
  std::array<bool, GLFW_KEY_LAST + 1> held_{};
  bool quit_ = false;
  bool scripted_ = false;  // handling a script's event

  std::deque<float> frameMs_;
  std::array<double, kPassCount> passMs_{};  // smoothed
  std::array<bool, kPassCount> passSeen_{};
  std::size_t scriptNext_ = 0;
};

Viewer::Viewer(Scene scene, const ViewerOptions& options)
    : scene_(std::move(scene)), options_(options), settings_(options.render), time_(options.startTime) {
  scenePath_ = scene_.cameraPath;
  const glm::vec3 d = -glm::normalize(scene_.sun.wsDirection);  // toward the sun
  sunAzimuth_ = std::atan2(d.x, d.z);
  sunElevation_ = std::asin(std::clamp(d.y, -1.0f, 1.0f));
  if (!hasDisplay())
    throw ViewerError("no display to open a window on: use 'shadowfit render' for images, or run the viewer "
                      "under xvfb-run (e.g. xvfb-run -a shadowfit view)");
  glfwSetErrorCallback([](int, const char* description) { lastGlfwError = description ? description : ""; });
  if (!glfwInit())
    throw ViewerError("cannot open the display (" + lastGlfwError + "): use 'shadowfit render', or run under xvfb-run");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(options.width, options.height, "shadowfit view", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw ViewerError("cannot create an OpenGL 4.5 core window (" + lastGlfwError + ")");
  }
  glfwMakeContextCurrent(window_);
  const bool driven = options.frames >= 0 || !options.script.empty();
  glfwSwapInterval(driven ? 0 : 1);
  glfwSetWindowUserPointer(window_, this);
  // Ours first: ImGui's backend chains to them and we skip what the panel captures.
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) { of(w).onKey(key, action, mods); });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) { of(w).onMouseButton(button, action); });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
    of(w).onCursor(glm::vec2(static_cast<float>(x), static_cast<float>(y)));
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { of(w).onScroll(static_cast<float>(dy)); });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");
  camera_.startFrom(scene_.cameraPath.evaluate(time_));
}

Viewer::~Viewer() {
  overlay_.texture = {};
  thumbnail_.reset();
  metrics_.reset();
  renderer_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

glm::vec3 Viewer::sunDirection() const {
  const glm::vec3 toSun(std::cos(sunElevation_) * std::sin(sunAzimuth_), std::sin(sunElevation_),
                        std::cos(sunElevation_) * std::cos(sunAzimuth_));
  return -toSun;
}

void Viewer::setTechnique(FitTechnique t) {
  if (settings_.fit.technique != t) settings_.fit.technique = t, dirty_ = true;
  // The scene fit has one layer; the others keep the count the user chose for them.
  if (t == FitTechnique::SceneBounds) settings_.fit.partitions = 1;
  else if (settings_.fit.partitions == 1 && t == FitTechnique::Cascades) settings_.fit.partitions = 4;
}

void Viewer::setPartitions(int count) {
  if (settings_.fit.technique == FitTechnique::SceneBounds) count = 1;
  if (settings_.fit.partitions != count) settings_.fit.partitions = count, dirty_ = true;
}

void Viewer::onKey(int key, int action, int mods) {
  if (key < 0 || key > GLFW_KEY_LAST) return;
  if (action == GLFW_RELEASE) held_[static_cast<std::size_t>(key)] = false;
  if (!scripted_ && ImGui::GetIO().WantCaptureKeyboard) return;
  if (action == GLFW_PRESS) held_[static_cast<std::size_t>(key)] = true;
  if (action != GLFW_PRESS) return;
  const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
  switch (key) {
    case GLFW_KEY_1: setTechnique(kTechniques[0]); break;
    case GLFW_KEY_2: setTechnique(kTechniques[1]); break;
    case GLFW_KEY_3: setTechnique(kTechniques[2]); break;
    case GLFW_KEY_4: setTechnique(kTechniques[3]); break;
    case GLFW_KEY_K: {
      const std::size_t at = indexOf(kPartitionCounts, settings_.fit.partitions);
      setPartitions(kPartitionCounts[(at + (shift ? kPartitionCounts.size() - 1 : 1)) % kPartitionCounts.size()]);
      break;
    }
    case GLFW_KEY_P: overlayMode_ = overlayMode_ == OverlayMode::Partition ? OverlayMode::None : OverlayMode::Partition; break;
    case GLFW_KEY_F: {
      const std::vector<std::string> names = ShadowFilter::names();
      const auto at = static_cast<std::size_t>(std::find(names.begin(), names.end(), settings_.filter.name()) - names.begin());
      settings_.filter = *ShadowFilter::parse(names[(at + (shift ? names.size() - 1 : 1)) % names.size()]);
      dirty_ = true;
      break;
    }
    case GLFW_KEY_R: {
      const std::size_t at = indexOf(kShadowResolutions, settings_.shadowResolution);
      settings_.shadowResolution = kShadowResolutions[(at + (shift ? kShadowResolutions.size() - 1 : 1)) % kShadowResolutions.size()];
      dirty_ = true;
      break;
    }
    case GLFW_KEY_L:
      settings_.light = settings_.light == LightType::Sun ? LightType::Spot : LightType::Sun;
      dirty_ = true;
      break;
    case GLFW_KEY_I: settings_.inset = !settings_.inset, dirty_ = true; break;
    case GLFW_KEY_H: overlayMode_ = overlayMode_ == OverlayMode::TexelDensity ? OverlayMode::None : OverlayMode::TexelDensity; break;
    case GLFW_KEY_E:
      if (overlayMode_ == OverlayMode::Error) overlayMode_ = OverlayMode::None;
      else errorRequested_ = true;
      break;
    case GLFW_KEY_T: gpuTimers_ = !gpuTimers_; break;
    case GLFW_KEY_SPACE: playing_ = !playing_; break;
    case GLFW_KEY_LEFT: time_ = std::max(0.0, time_ - 0.5); break;
    case GLFW_KEY_RIGHT: time_ += 0.5; break;
    case GLFW_KEY_C: {
      const CameraPose now = scene_.cameraPath.evaluate(time_);
      camera_.mode = camera_.mode == CameraMode::Path ? CameraMode::Orbit
                     : camera_.mode == CameraMode::Orbit ? CameraMode::Fly : CameraMode::Path;
      if (camera_.mode == CameraMode::Orbit) camera_.startFrom(now);
      break;
    }
    case GLFW_KEY_TAB: panel_ = !panel_; break;
    case GLFW_KEY_ESCAPE: quit_ = true; break;
    default: break;
  }
}

void Viewer::onMouseButton(int button, int action) {
  const bool down = action == GLFW_PRESS;
  if (down && !scripted_ && ImGui::GetIO().WantCaptureMouse) return;
  if (button == GLFW_MOUSE_BUTTON_LEFT) {
    if (down && camera_.mode == CameraMode::Path) {  // dragging the view leaves the path for an orbit
      camera_.mode = CameraMode::Orbit;
      camera_.startFrom(scene_.cameraPath.evaluate(time_));
    }
    leftDown_ = down;
  }
  if (button == GLFW_MOUSE_BUTTON_RIGHT) rightDown_ = down;
}

void Viewer::onCursor(const glm::vec2& position) {
  const glm::vec2 delta = position - cursor_;
  cursor_ = position;
  if (leftDown_) camera_.drag(delta);
  if (rightDown_) {  // the sun: horizontal drag turns it about the vertical, vertical drag raises it
    sunAzimuth_ += 0.01f * delta.x;
    sunElevation_ = std::clamp(sunElevation_ - 0.01f * delta.y, 0.02f, 1.55f);
  }
}

void Viewer::onScroll(float steps) {
  if (!scripted_ && ImGui::GetIO().WantCaptureMouse) return;
  if (camera_.mode == CameraMode::Path) {
    camera_.mode = CameraMode::Orbit;
    camera_.startFrom(scene_.cameraPath.evaluate(time_));
  }
  camera_.scroll(steps);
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
      case ScriptEvent::Type::Quit: quit_ = true; break;
    }
  }
  scripted_ = false;
}

void Viewer::rebuildIfNeeded(int width, int height) {
  if (!dirty_ && width == rendererWidth_ && height == rendererHeight_) return;
  metrics_.reset();
  renderer_.reset();
  settings_.width = width;
  settings_.height = height;
  renderer_ = std::make_unique<Renderer>(scene_, settings_);
  rendererWidth_ = width;
  rendererHeight_ = height;
  dirty_ = false;
  passSeen_ = {};
  if (overlayMode_ == OverlayMode::Error) overlayMode_ = OverlayMode::None;  // it showed the old settings
  errorMetrics_.reset();
}

void Viewer::updateOverlay() {
  if (overlayMode_ != OverlayMode::TexelDensity && overlayMode_ != OverlayMode::Partition && !errorRequested_) return;
  // The metrics pass (built on first use: most sessions never need it), once per frame.
  if (!metrics_) metrics_ = std::make_unique<MetricsPass>(*renderer_);
  const PixelSamples samples = metrics_->run();
  if (!errorRequested_) {
    overlay_.upload(overlayMode_ == OverlayMode::Partition ? partitionMap(samples, settings_.fit.partitions)
                                                           : texelDensityMap(samples));
  } else {
    // Ray-traced truth for this frame only: it costs far more than the frame.
    if (!rays_) rays_ = std::make_unique<RayScene>(scene_);
    rays_->update(renderer_->frame());
    const std::vector<Truth> truth = rays_->traceShadows(samples, scene_.light(settings_.light));
    overlay_.upload(errorMap(samples, truth));
    errorMetrics_ = measureShadows(samples, truth);
    overlayMode_ = OverlayMode::Error;
    errorRequested_ = false;
    playing_ = false;  // the map belongs to this moment
  }
}

void Viewer::drawLightView() {
  // The scene fit's light space as a square (its depth map where one exists), the fitted
  // rectangle (crop T) outlined in it.
  const float side = 120.0f;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (thumbnailValid_)  // the thumbnail's row 0 is the map's bottom: flip v
    draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(thumbnail_->texture())), origin,
                   ImVec2(origin.x + side, origin.y + side), ImVec2(0, 1), ImVec2(1, 0));
  else
    draw->AddRectFilled(origin, ImVec2(origin.x + side, origin.y + side), IM_COL32(40, 40, 48, 255));
  draw->AddRect(origin, ImVec2(origin.x + side, origin.y + side), IM_COL32(160, 160, 160, 255));
  const bool anyFitted =
      layers_ && std::any_of(layers_->begin(), layers_->end(), [](const LightLayer& l) { return l.used && l.crop.fitted; });
  if (anyFitted) {
    // fitted = scale * base + bias, so a crop covers base in [(-1 - bias) / scale, (1 - bias) / scale].
    auto toPanel = [&](float ndc, bool vertical) {
      const float u = std::clamp(0.5f * ndc + 0.5f, 0.0f, 1.0f);
      return vertical ? origin.y + (1.0f - u) * side : origin.x + u * side;
    };
    std::string shares;
    for (std::size_t k = 0; k < layers_->size(); ++k) {
      const LightLayer& layer = (*layers_)[k];
      char share[32];
      std::snprintf(share, sizeof(share), "%s%s", shares.empty() ? "" : " ", layer.used ? "" : "-");
      shares += share;
      if (!layer.used || !layer.crop.fitted) continue;
      const LightCrop& crop = layer.crop;
      const float x0 = (-1.0f - crop.bias.x) / crop.scale.x, x1 = (1.0f - crop.bias.x) / crop.scale.x;
      const float y0 = (-1.0f - crop.bias.y) / crop.scale.y, y1 = (1.0f - crop.bias.y) / crop.scale.y;
      const glm::u8vec4 c = layers_->size() == 1 ? glm::u8vec4(255, 210, 60, 255) : kLayerColors[k % 8];
      draw->AddRect(ImVec2(toPanel(x0, false), toPanel(y1, true)), ImVec2(toPanel(x1, false), toPanel(y0, true)),
                    IM_COL32(c.x, c.y, c.z, 255), 0.0f, 0, 2.0f);
      std::snprintf(share, sizeof(share), "%.2f%%", 100.0 / (crop.scale.x * crop.scale.y));
      shares += share;
    }
    ImGui::Dummy(ImVec2(side, side));
    ImGui::Text("%s of the scene fit: %s", layers_->size() == 1 ? "fitted rectangle" : "layers", shares.c_str());
  } else {
    ImGui::Dummy(ImVec2(side, side));
    ImGui::TextUnformatted(settings_.fit.technique == FitTechnique::SceneBounds ? "basic: the whole scene fit"
                                                                                 : "no fit this frame (fallback)");
  }
}

void Viewer::drawPanel() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  // Top right: the in-frame shadow-map inset sits in the lower left.
  ImGui::SetNextWindowPos(ImVec2(display.x - 6.0f, 6.0f), ImGuiCond_Once, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(200, 60), ImVec2(300, std::max(60.0f, display.y - 12.0f)));
  ImGui::SetNextWindowSize(ImVec2(std::min(300.0f, 0.45f * display.x), 0), ImGuiCond_Once);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("shadowfit", nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize);
  const float mean = frameMs_.empty() ? 0.0f : std::accumulate(frameMs_.begin(), frameMs_.end(), 0.0f) / static_cast<float>(frameMs_.size());
  ImGui::Text("%s  %dx%d  %zu triangles", scene_.name.c_str(), rendererWidth_, rendererHeight_, scene_.triangleCount());
  ImGui::Text("frame %.1f ms (%.1f fps)", mean, mean > 0.0f ? 1000.0f / mean : 0.0f);
  std::vector<float> graph(frameMs_.begin(), frameMs_.end());
  ImGui::PlotLines("##frames", graph.data(), static_cast<int>(graph.size()), 0, "frame ms", 0.0f, std::max(1.0f, 2.0f * mean),
                   ImVec2(260, 50));  // a fixed width: -1 collapses in an auto-resizing window

  int technique = static_cast<int>(indexOf(kTechniques, settings_.fit.technique));
  const char* techniques[] = {"basic (1)", "fit-visible (2)", "fit-shadowed (3)", "csm (4)"};
  if (ImGui::Combo("technique", &technique, techniques, 4)) setTechnique(kTechniques[static_cast<std::size_t>(technique)]);
  int partitions = static_cast<int>(indexOf(kPartitionCounts, settings_.fit.partitions));
  const char* partitionNames[] = {"1", "2", "4", "8"};
  if (ImGui::Combo("layers (K)", &partitions, partitionNames, 4))
    setPartitions(kPartitionCounts[static_cast<std::size_t>(partitions)]);
  const std::vector<std::string> filters = ShadowFilter::names();
  int filter = static_cast<int>(std::find(filters.begin(), filters.end(), settings_.filter.name()) - filters.begin());
  if (ImGui::Combo("filter (F)", &filter, [](void* data, int i, const char** out) {
        *out = (*static_cast<const std::vector<std::string>*>(data))[static_cast<std::size_t>(i)].c_str();
        return true;
      }, const_cast<std::vector<std::string>*>(&filters), static_cast<int>(filters.size()))) {
    settings_.filter = *ShadowFilter::parse(filters[static_cast<std::size_t>(filter)]);
    dirty_ = true;
  }
  int resolution = static_cast<int>(indexOf(kShadowResolutions, settings_.shadowResolution));
  const char* resolutions[] = {"256", "512", "1024", "2048", "4096"};
  if (ImGui::Combo("shadow map (R)", &resolution, resolutions, 5))
    settings_.shadowResolution = kShadowResolutions[static_cast<std::size_t>(resolution)], dirty_ = true;
  int light = settings_.light == LightType::Sun ? 0 : 1;
  const char* lights[] = {"sun", "spot"};
  if (ImGui::Combo("light (L)", &light, lights, 2)) settings_.light = light == 0 ? LightType::Sun : LightType::Spot, dirty_ = true;
  if (ImGui::CollapsingHeader("fitting options and bias")) {
    auto choice = [this](const char* label, int current, std::initializer_list<const char*> names, auto apply) {
      std::vector<const char*> items(names);
      if (ImGui::Combo(label, &current, items.data(), static_cast<int>(items.size()))) apply(current), dirty_ = true;
    };
    choice("control", settings_.fit.source == ControlSource::ControlTexture ? 1 : 0, {"depth", "texture"},
           [this](int v) { settings_.fit.source = v ? ControlSource::ControlTexture : ControlSource::CameraDepth; });
    choice("reduce", static_cast<int>(settings_.fit.reduction), {"gpu", "gpu-single-group", "cpu"},
           [this](int v) { settings_.fit.reduction = static_cast<Reduction>(v); });
    choice("depth range", settings_.fit.depthRange == DepthRange::Tight ? 1 : 0, {"scene", "tight"},
           [this](int v) { settings_.fit.depthRange = v ? DepthRange::Tight : DepthRange::Scene; });
    choice("light depth", settings_.fit.lightDepth == LightDepth::Linear ? 1 : 0, {"projective", "linear"},
           [this](int v) { settings_.fit.lightDepth = v ? LightDepth::Linear : LightDepth::Projective; });
    ImGui::SliderFloat("bias constant", &settings_.bias.constantTexels, 0.0f, 4.0f);
    if (ImGui::IsItemDeactivatedAfterEdit()) dirty_ = true;
    ImGui::SliderFloat("bias slope", &settings_.bias.slopeTexels, 0.0f, 8.0f);
    if (ImGui::IsItemDeactivatedAfterEdit()) dirty_ = true;
  }

  if (ImGui::CollapsingHeader("animation, camera, sun")) {
    if (ImGui::Button(playing_ ? "pause (space)" : "play (space)")) playing_ = !playing_;
    ImGui::SameLine();
    ImGui::SliderFloat("speed", &speed_, 0.0f, 4.0f, "%.2fx");
    float t = static_cast<float>(time_);
    if (ImGui::SliderFloat("time (<- ->)", &t, 0.0f, static_cast<float>(std::max(20.0, scenePath_.duration())), "%.2f s"))
      time_ = t;
    int mode = static_cast<int>(camera_.mode);
    const char* modes[] = {"path", "orbit (drag)", "fly (drag + WASD, Q/Z)"};
    if (ImGui::Combo("camera (C)", &mode, modes, 3)) {
      const CameraPose now = scene_.cameraPath.evaluate(time_);
      camera_.mode = static_cast<CameraMode>(mode);
      if (camera_.mode != CameraMode::Path) camera_.startFrom(now);
    }
    float azimuth = glm::degrees(sunAzimuth_), elevation = glm::degrees(sunElevation_);
    if (ImGui::SliderFloat("sun azimuth", &azimuth, -180.0f, 180.0f, "%.0f deg")) sunAzimuth_ = glm::radians(azimuth);
    if (ImGui::SliderFloat("sun elevation", &elevation, 1.0f, 89.0f, "%.0f deg")) sunElevation_ = glm::radians(elevation);
  }

  if (ImGui::CollapsingHeader("GPU time per pass", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Checkbox("timers (T)", &gpuTimers_);
    if (gpuTimers_) {
      double total = 0.0;
      for (std::size_t p = 0; p < kPassCount; ++p)
        if (passSeen_[p]) {
          ImGui::Text("  %-10s %7.2f ms", toString(static_cast<Pass>(p)), passMs_[p]);
          total += passMs_[p];
        }
      ImGui::Text("  %-10s %7.2f ms", "GPU total", total);
    }
  }
  if (ImGui::CollapsingHeader("overlays", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool inset = settings_.inset;
    if (ImGui::Checkbox("shadow-map inset (I)", &inset)) settings_.inset = inset, dirty_ = true;
    if (settings_.inset) drawLightView();
    bool heat = overlayMode_ == OverlayMode::TexelDensity;
    if (ImGui::Checkbox("texels per pixel (H)", &heat)) overlayMode_ = heat ? OverlayMode::TexelDensity : OverlayMode::None;
    bool layers = overlayMode_ == OverlayMode::Partition;
    if (ImGui::Checkbox("layer per pixel (P)", &layers)) overlayMode_ = layers ? OverlayMode::Partition : OverlayMode::None;
    if (ImGui::Button("error map vs ray-traced truth (E)")) errorRequested_ = true;
    if (overlayMode_ == OverlayMode::Error && errorMetrics_)
      ImGui::Text("mismatch %.3f%% (false lit %.3f%%, false shadow %.3f%%)", 100.0 * errorMetrics_->mismatch,
                  100.0 * errorMetrics_->falseLit, 100.0 * errorMetrics_->falseShadow);
  }
  ImGui::TextDisabled("Tab hides this panel; right-drag moves the sun");
  ImGui::End();
}

void Viewer::saveScreenshot(const std::string& path, int width, int height) const {
  std::vector<std::uint8_t> bottomUp(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  Image image = imageFromBottomUpRows(width, height, bottomUp);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // the window's alpha means nothing
  writePng(path, image);
}

ViewerSummary Viewer::run() {
  const bool fixedStep = options_.frames >= 0 || !options_.script.empty();
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  long frame = 0;
  for (; !glfwWindowShouldClose(window_) && !quit_; ++frame) {
    glfwPollEvents();
    std::vector<std::string> screenshots;
    applyScript(frame, screenshots);
    const auto now = std::chrono::steady_clock::now();
    const double wallDt = std::chrono::duration<double>(now - last).count();
    last = now;
    if (frame > 0) {
      frameMs_.push_back(static_cast<float>(1000.0 * wallDt));
      if (frameMs_.size() > kGraphFrames) frameMs_.pop_front();
    }
    const double dt = fixedStep ? options_.stepSeconds : std::min(wallDt, 0.25);
    if (playing_ && frame > 0) time_ += dt * speed_;
    auto heldAxis = [this](int plus, int minus) {
      return (held_[static_cast<std::size_t>(plus)] ? 1.0f : 0.0f) - (held_[static_cast<std::size_t>(minus)] ? 1.0f : 0.0f);
    };
    camera_.move(glm::vec3(heldAxis(GLFW_KEY_W, GLFW_KEY_S), heldAxis(GLFW_KEY_D, GLFW_KEY_A), heldAxis(GLFW_KEY_Q, GLFW_KEY_Z)),
                 static_cast<float>(dt));
    scene_.cameraPath = camera_.mode == CameraMode::Path ? scenePath_ : CameraPath({CameraKey{0.0, camera_.pose()}});
    scene_.sun.wsDirection = sunDirection();

    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    if (width <= 0 || height <= 0) continue;  // minimised
    rebuildIfNeeded(width, height);
    renderer_->timers().setEnabled(gpuTimers_);
    renderer_->render(time_);
    for (const PassTimes& times : renderer_->timers().collect())
      for (std::size_t p = 0; times.frame > 0 && p < kPassCount; ++p)
        if (times.ms[p]) {
          passMs_[p] = passSeen_[p] ? 0.9 * passMs_[p] + 0.1 * *times.ms[p] : *times.ms[p];
          passSeen_[p] = true;
        }
    layers_.reset();
    thumbnailValid_ = false;
    if (settings_.inset && panel_) {  // the light view lives in the panel
      if (settings_.fit.technique != FitTechnique::SceneBounds) layers_ = renderer_->fitter().recentLayers();
      // Behind the rectangle, a map of the whole scene fit where one exists: S' (fit-shadowed) or
      // basic's own map; fit-visible renders none.
      const bool coarse = renderer_->fitter().needsCoarsePass();
      if (coarse || settings_.fit.technique == FitTechnique::SceneBounds) {
        if (!thumbnail_) thumbnail_ = std::make_unique<DepthThumbnail>();
        thumbnail_->draw(coarse ? renderer_->fitter().coarseMap() : renderer_->shadowMapTexture(), coarse);
        thumbnailValid_ = true;
      }
    }
    updateOverlay();

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glBlitNamedFramebuffer(renderer_->colorFramebuffer(), 0, 0, 0, width, height, 0, 0, width, height,
                           GL_COLOR_BUFFER_BIT, GL_NEAREST);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (overlayMode_ != OverlayMode::None && overlay_.texture)
      ImGui::GetBackgroundDrawList()->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(overlay_.texture.id())),
                                               ImVec2(0, 0), ImGui::GetIO().DisplaySize);
    if (panel_) drawPanel();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    // The last frame: --frames reached, Escape, a script's quit or the window closed.
    const bool lastFrame = (options_.frames >= 0 && frame + 1 >= options_.frames) || quit_ || glfwWindowShouldClose(window_);
    for (const std::string& file : screenshots) saveScreenshot(file, width, height);
    if (lastFrame && !options_.screenshot.empty()) saveScreenshot(options_.screenshot, width, height);
    glfwSwapBuffers(window_);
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
