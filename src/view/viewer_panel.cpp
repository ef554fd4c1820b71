#include "view/viewer_panel.hpp"
#include "render/testbed_shaders.hpp"

#include "gl/gl_handles.hpp"
#include "gl/shader_library.hpp"
#include "report/metric_images.hpp"

#include <epoxy/gl.h>
#include <imgui.h>
#include <shadowfit/names.hpp>

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

namespace shadowfit {

// A depth map drawn into a small RGBA8 texture for the panel (shaders/shadow_inset.frag): a plain
// 2D map (S') or layer 0 of a shadow-map set (basic's).
class DepthThumbnail {
 public:
  static constexpr int kSide = 128;
  DepthThumbnail() {
    const gl::ShaderLibrary shaders = gl::testbedShaderLibrary();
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


void ViewerPanel::drawLightView(const ViewerState& state) {
  // The scene fit's light space as a square (its depth map where one exists), the fitted
  // rectangle (crop T) outlined in it. A point light's six faces are six squares, 3 across and 2
  // down as in its S' atlas (face k at column k % 3, row k / 3 from the bottom), each with its
  // face's rectangles.
  const bool cube = state.settings.fit.light == LightType::Point;
  const float side = cube ? 60.0f : 120.0f;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 extent(origin.x + (cube ? 3.0f : 1.0f) * side, origin.y + (cube ? 2.0f : 1.0f) * side);
  auto faceOrigin = [&](std::size_t k) {
    return cube ? ImVec2(origin.x + static_cast<float>(k % 3) * side, origin.y + static_cast<float>(1 - k / 3) * side) : origin;
  };
  ImDrawList* draw = ImGui::GetWindowDrawList();
  if (thumbnailValid_)  // the thumbnail's row 0 is the map's bottom: flip v
    draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(thumbnail_->texture())), origin, extent,
                   ImVec2(0, 1), ImVec2(1, 0));
  else
    draw->AddRectFilled(origin, extent, IM_COL32(40, 40, 48, 255));
  for (std::size_t k = 0; k < (cube ? 6u : 1u); ++k) {
    const ImVec2 o = faceOrigin(k);
    draw->AddRect(o, ImVec2(o.x + side, o.y + side), IM_COL32(160, 160, 160, 255));
  }
  const bool anyFitted =
      layers_ && std::any_of(layers_->begin(), layers_->end(), [](const LightLayer& l) { return l.used && l.crop.fitted; });
  if (anyFitted) {
    // fitted = scale * base + bias, so a crop covers base in [(-1 - bias) / scale, (1 - bias) / scale].
    auto toPanel = [&](float ndc, bool vertical, std::size_t face) {
      const float u = std::clamp(0.5f * ndc + 0.5f, 0.0f, 1.0f);
      const ImVec2 o = faceOrigin(face);
      return vertical ? o.y + (1.0f - u) * side : o.x + u * side;
    };
    std::string shares;
    const std::size_t perFace = cube ? std::max<std::size_t>(layers_->size() / 6, 1) : layers_->size();
    for (std::size_t k = 0; k < layers_->size(); ++k) {
      const std::size_t face = k / perFace;
      const LightLayer& layer = (*layers_)[k];
      char share[32];
      std::snprintf(share, sizeof(share), "%s%s", shares.empty() ? "" : " ", layer.used ? "" : "-");
      shares += share;
      if (!layer.used || !layer.crop.fitted) continue;
      const LightCrop& crop = layer.crop;
      const float x0 = (-1.0f - crop.bias.x) / crop.scale.x, x1 = (1.0f - crop.bias.x) / crop.scale.x;
      const float y0 = (-1.0f - crop.bias.y) / crop.scale.y, y1 = (1.0f - crop.bias.y) / crop.scale.y;
      const glm::u8vec4 c = layers_->size() == 1 ? glm::u8vec4(255, 210, 60, 255) : kLayerColors[k % 8];
      draw->AddRect(ImVec2(toPanel(x0, false, face), toPanel(y1, true, face)), ImVec2(toPanel(x1, false, face), toPanel(y0, true, face)),
                    IM_COL32(c.x, c.y, c.z, 255), 0.0f, 0, 2.0f);
      std::snprintf(share, sizeof(share), "%.2f%%", 100.0 / (crop.scale.x * crop.scale.y));
      shares += share;
    }
    ImGui::Dummy(ImVec2(extent.x - origin.x, extent.y - origin.y));
    ImGui::Text("%s of the scene fit: %s", layers_->size() == 1 ? "fitted rectangle" : cube ? "faces" : "layers",
                shares.c_str());
  } else {
    ImGui::Dummy(ImVec2(extent.x - origin.x, extent.y - origin.y));
    ImGui::TextUnformatted(state.settings.fit.technique == FitTechnique::SceneBounds ? "basic: the whole scene fit"
                                                                                 : "no fit this frame (fallback)");
  }
}


namespace {

// The frame time and its graph.
void drawFrameStats(const ViewerState& state, const Scene& scene, glm::ivec2 rendererSize) {
  const float mean = state.frameMs.empty() ? 0.0f : std::accumulate(state.frameMs.begin(), state.frameMs.end(), 0.0f) / static_cast<float>(state.frameMs.size());
  ImGui::Text("%s  %dx%d  %zu triangles", scene.name.c_str(), rendererSize.x, rendererSize.y, scene.triangleCount());
  ImGui::Text("frame %.1f ms (%.1f fps)", mean, mean > 0.0f ? 1000.0f / mean : 0.0f);
  std::vector<float> graph(state.frameMs.begin(), state.frameMs.end());
  ImGui::PlotLines("##frames", graph.data(), static_cast<int>(graph.size()), 0, "frame ms", 0.0f, std::max(1.0f, 2.0f * mean),
                   ImVec2(260, 50));  // a fixed width: -1 collapses in an auto-resizing window
}

// The settings' technique as the command line spells it (docs/reference/techniques.md).
std::string techniqueEntryOf(const RenderSettings& settings) {
  TechniqueEntry entry = TechniqueEntry::of(settings.fit);
  if (settings.casterPass != CasterDrawing::PerLayer) entry.callerFlags.emplace_back(toString(settings.casterPass));
  return entry.text();
}

// Technique, layers, filter, resolution and light: the keys' choices.
void drawMainChoices(ViewerState& state) {
  int technique = static_cast<int>(indexOf(kViewerTechniques, state.settings.fit.technique));
  std::vector<std::string> labels;  // "fit-visible (2)": the name and its key
  std::vector<const char*> techniques;
  for (std::size_t i = 0; i < kViewerTechniques.size(); ++i)
    labels.push_back(std::string(toString(kViewerTechniques[i])) + " (" + std::to_string(i + 1) + ")");
  for (const std::string& label : labels) techniques.push_back(label.c_str());
  if (ImGui::Combo("technique", &technique, techniques.data(), static_cast<int>(techniques.size())))
    state.setTechnique(kViewerTechniques[static_cast<std::size_t>(technique)]);
  int partitions = static_cast<int>(indexOf(kViewerLayerCounts, state.settings.fit.partitions));
  const char* partitionNames[] = {"1", "2", "4", "6", "8"};
  if (ImGui::Combo("layers (K)", &partitions, partitionNames, 5))
    state.setLayers(kViewerLayerCounts[static_cast<std::size_t>(partitions)]);
  const std::vector<std::string> filters = ShadowFilter::names();
  int filter = static_cast<int>(std::find(filters.begin(), filters.end(), state.settings.fit.filter.name()) - filters.begin());
  if (ImGui::Combo("filter (F)", &filter, [](void* data, int i, const char** out) {
        *out = (*static_cast<const std::vector<std::string>*>(data))[static_cast<std::size_t>(i)].c_str();
        return true;
      }, const_cast<std::vector<std::string>*>(&filters), static_cast<int>(filters.size()))) {
    state.settings.fit.filter = *ShadowFilter::parse(filters[static_cast<std::size_t>(filter)]);
    state.dirty = true;
  }
  int resolution = static_cast<int>(indexOf(kViewerShadowResolutions, state.settings.fit.shadowResolution));
  const char* resolutions[] = {"256", "512", "1024", "2048", "4096"};
  if (ImGui::Combo("shadow map (R)", &resolution, resolutions, 5))
    state.settings.fit.shadowResolution = kViewerShadowResolutions[static_cast<std::size_t>(resolution)], state.dirty = true;
  int light = static_cast<int>(state.settings.fit.light);
  const char* lights[] = {"sun", "spot", "point"};
  if (ImGui::Combo("light (L)", &light, lights, 3)) state.setLight(static_cast<LightType>(light));
  ImGui::Text("--technique %s", techniqueEntryOf(state.settings).c_str());
}

// The lamps' shadows (collapsed): the rule, its size, the lookup's filter, the keep test and the
// cache, each taken only when the lamps' findProblem() allows it.
void drawLampOptions(ViewerState& state) {
  if (!ImGui::CollapsingHeader("lamps' shadows (G)")) return;
  if (state.lampsAvailable > 0) {  // the renderer is rebuilt once the slider is let go (it sets the value from the mouse)
    int count = state.lampCount < 0 ? state.lampsAvailable : state.lampCount;
    ImGui::SliderInt("lamps shaded", &count, 0, state.lampsAvailable);
    if (ImGui::IsItemDeactivatedAfterEdit()) state.setLampCount(count);
  }
  LampShadowSettings lamps = state.settings.lamps;
  int rule = static_cast<int>(lamps.rule);
  const char* rules[] = {"none", "per-light", "atlas", "fit-atlas"};
  if (ImGui::Combo("lamp rule", &rule, rules, 4)) {
    lamps.rule = static_cast<LampShadowRule>(rule);
    lamps.keepShadowed = lamps.keepShadowed && lamps.rule == LampShadowRule::FitAtlas;
    lamps.holdStill = lamps.rule == LampShadowRule::FitAtlas && lamps.cache;
  }
  const int sides[] = {512, 1024, 2048, 4096, 8192, 16384};
  const char* sideNames[] = {"512", "1024", "2048", "4096", "8192", "16384"};
  int side = static_cast<int>(std::find(std::begin(sides), std::end(sides), lamps.resolution) - std::begin(sides));
  if (ImGui::Combo("lamp map side", &side, sideNames, 6)) lamps.resolution = sides[side % 6];
  std::vector<std::string> filters;
  for (const std::string& name : ShadowFilter::names())
    if (name != "pcss" && name != "evsm") filters.push_back(name);  // the sun's own (LightFitter)
  int filter = static_cast<int>(std::find(filters.begin(), filters.end(), lamps.filter.name()) - filters.begin());
  if (ImGui::Combo("lamp filter", &filter, [](void* data, int i, const char** out) {
        *out = (*static_cast<const std::vector<std::string>*>(data))[static_cast<std::size_t>(i)].c_str();
        return true;
      }, &filters, static_cast<int>(filters.size())))
    lamps.filter = *ShadowFilter::parse(filters[static_cast<std::size_t>(filter)]);
  if (lamps.rule == LampShadowRule::FitAtlas) ImGui::Checkbox("+shadowed (keep test)", &lamps.keepShadowed);
  if (ImGui::Checkbox("+cache", &lamps.cache)) lamps.holdStill = lamps.rule == LampShadowRule::FitAtlas && lamps.cache;
  if (toString(lamps) != toString(state.settings.lamps)) state.setLampShadows(lamps);
  ImGui::Text("--lamp-technique %s", toString(state.settings.lamps).c_str());
}

// The fitting options and the bias (collapsed).
void drawFittingOptions(ViewerState& state) {
  if (ImGui::CollapsingHeader("fitting options and bias")) {
    // A combo over the names of an enum's values (the same names as the command line's).
    auto choice = [&state](const char* label, auto& target, const std::vector<std::string>& names, auto parse) {
      using Enum = std::remove_reference_t<decltype(target)>;
      std::vector<const char*> items;
      for (const std::string& n : names) items.push_back(n.c_str());
      int current = static_cast<int>(std::find(names.begin(), names.end(), toString(target)) - names.begin());
      if (ImGui::Combo(label, &current, items.data(), static_cast<int>(items.size()))) {
        target = Enum(*parse(names[static_cast<std::size_t>(current)]));
        state.dirty = true;
      }
    };
    LightFitSettings& fit = state.settings.fit;
    choice("control", fit.research.source, namesOf<ControlSource>(), fromString<ControlSource>);
    choice("reduce", fit.research.reduction, namesOf<Reduction>(), fromString<Reduction>);
    choice("depth range", fit.depthRange, namesOf<DepthRange>(), fromString<DepthRange>);
    choice("light depth", fit.lightDepth, namesOf<LightDepth>(), fromString<LightDepth>);
    choice("layer layout", fit.research.layout, namesOf<PartitionLayout>(), fromString<PartitionLayout>);
    choice("keep test", fit.research.keepTest, namesOf<KeepTest>(), fromString<KeepTest>);
    choice("stabilize", fit.stabilize, namesOf<Stabilize>(), fromString<Stabilize>);
    choice("caster pass", state.settings.casterPass, casterPassNames(), parseCasterPass);
    // Smooth characters (--tess): the flat cage, fixed factors, or the pixel bound.
    std::vector<std::string> tessellations{"flat", "1", "4", "16", "64", "pixel"};
    if (std::find(tessellations.begin(), tessellations.end(), toString(state.settings.tessellation)) == tessellations.end())
      tessellations.push_back(toString(state.settings.tessellation));
    choice("smooth surfaces", state.settings.tessellation, tessellations, parseTessellation);
    ImGui::SliderFloat("layer blend", &state.settings.fit.layerBlend, 0.0f, 0.5f);
    if (ImGui::IsItemDeactivatedAfterEdit()) state.dirty = true;
    ImGui::SliderFloat("bias constant", &state.settings.fit.bias.constantTexels, 0.0f, 4.0f);
    if (ImGui::IsItemDeactivatedAfterEdit()) state.dirty = true;
    ImGui::SliderFloat("bias slope", &state.settings.fit.bias.slopeTexels, 0.0f, 8.0f);
    if (ImGui::IsItemDeactivatedAfterEdit()) state.dirty = true;
  }
}

// Play, time, camera mode, the sun and the lamp.
void drawAnimationOptions(ViewerState& state, const CameraPath& scenePath) {
  if (ImGui::CollapsingHeader("animation, camera, sun")) {
    if (ImGui::Button(state.playing ? "pause (space)" : "play (space)")) state.playing = !state.playing;
    ImGui::SameLine();
    ImGui::SliderFloat("speed", &state.speed, 0.0f, 4.0f, "%.2fx");
    float t = static_cast<float>(state.time);
    if (ImGui::SliderFloat("time (<- ->)", &t, 0.0f, static_cast<float>(std::max(20.0, scenePath.duration())), "%.2f s"))
      state.time = t;
    int mode = static_cast<int>(state.camera.mode);
    const char* modes[] = {"path", "orbit (drag)", "fly (drag + WASD, Q/Z)"};
    if (ImGui::Combo("camera (C)", &mode, modes, 3)) {
      const CameraPose now = scenePath.evaluate(state.time);
      state.camera.mode = static_cast<CameraMode>(mode);
      if (state.camera.mode != CameraMode::Path) state.camera.startFrom(now);
    }
    float azimuth = glm::degrees(state.sunAzimuth), elevation = glm::degrees(state.sunElevation);
    if (ImGui::SliderFloat("sun azimuth", &azimuth, -180.0f, 180.0f, "%.0f deg")) state.sunAzimuth = glm::radians(azimuth);
    if (ImGui::SliderFloat("sun elevation", &elevation, 1.0f, 89.0f, "%.0f deg")) state.sunElevation = glm::radians(elevation);
    ImGui::DragFloat3("lamp (point light)", &state.lampPosition.x, 0.05f, -1e4f, 1e4f, "%.2f");
  }
}

void drawPassTimes(ViewerState& state) {
  if (ImGui::CollapsingHeader("GPU time per pass", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::Checkbox("timers (T)", &state.gpuTimers);
    if (state.gpuTimers) {
      double total = 0.0;
      for (std::size_t p = 0; p < kPassCount; ++p)
        if (state.passSeen[p]) {
          ImGui::Text("  %-10s %7.2f ms", toString(static_cast<Pass>(p)), state.passMs[p]);
          total += state.passMs[p];
        }
      ImGui::Text("  %-10s %7.2f ms", "GPU total", total);
    }
  }
}

}  // namespace

void ViewerPanel::drawOverlays(ViewerState& state) {
  if (ImGui::CollapsingHeader("overlays", ImGuiTreeNodeFlags_DefaultOpen)) {
    bool inset = state.settings.inset;
    if (ImGui::Checkbox("shadow-map inset (I)", &inset)) state.settings.inset = inset, state.dirty = true;
    if (state.settings.inset) drawLightView(state);
    bool heat = state.overlay == OverlayMode::TexelDensity;
    if (ImGui::Checkbox("texels per pixel (H)", &heat)) state.overlay = heat ? OverlayMode::TexelDensity : OverlayMode::None;
    bool layers = state.overlay == OverlayMode::Partition;
    if (ImGui::Checkbox("layer per pixel (P)", &layers)) state.overlay = layers ? OverlayMode::Partition : OverlayMode::None;
    if (ImGui::Button("error map vs ray-traced truth (E)")) state.errorRequested = true;
    if (state.overlay == OverlayMode::Error && state.errorMetrics)
      ImGui::Text("mismatch %.3f%% (false lit %.3f%%, false shadow %.3f%%)", 100.0 * state.errorMetrics->mismatch,
                  100.0 * state.errorMetrics->falseLit, 100.0 * state.errorMetrics->falseShadow);
    if (state.overlay == OverlayMode::Error && state.errorMetrics)
      ImGui::Text("flips %.3f%% since a step before (yellow; %.0f%% comparable)", 100.0 * state.errorMetrics->temporalFlips,
                  100.0 * state.errorMetrics->temporalComparableShare);
  }
}

void ViewerPanel::draw(ViewerState& state, const Scene& scene, const CameraPath& scenePath, glm::ivec2 rendererSize) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  // Top right: the in-frame shadow-map inset sits in the lower left.
  ImGui::SetNextWindowPos(ImVec2(display.x - 6.0f, 6.0f), ImGuiCond_Once, ImVec2(1.0f, 0.0f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(200, 60), ImVec2(300, std::max(60.0f, display.y - 12.0f)));
  ImGui::SetNextWindowSize(ImVec2(std::min(300.0f, 0.45f * display.x), 0), ImGuiCond_Once);
  ImGui::SetNextWindowBgAlpha(0.85f);
  ImGui::Begin("shadowfit", nullptr, ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_AlwaysAutoResize);
  drawFrameStats(state, scene, rendererSize);
  drawMainChoices(state);
  drawLampOptions(state);
  drawFittingOptions(state);
  drawAnimationOptions(state, scenePath);
  drawPassTimes(state);
  drawOverlays(state);
  ImGui::TextDisabled("Tab hides this panel; right-drag moves the sun");
  ImGui::End();
}

ViewerPanel::ViewerPanel() = default;
ViewerPanel::~ViewerPanel() = default;

void ViewerPanel::prepare(Renderer& renderer, const ViewerState& state) {
  layers_.reset();
  thumbnailValid_ = false;
  if (!state.settings.inset || !state.panel) return;  // the light view lives in the panel
  if (state.settings.fit.technique != FitTechnique::SceneBounds) layers_ = renderer.fitter().recentLayers();
  // Behind the rectangles, a map of the whole scene fit where one exists: S' (fit-shadowed) or
  // basic's own map; fit-visible and csm render none.
  const bool coarse = needsCoarsePass(renderer.fitter().settings());
  // (A point light's basic draws six faces: no one map to show behind them.)
  const bool basicMap = state.settings.fit.technique == FitTechnique::SceneBounds && state.settings.fit.light != LightType::Point;
  if (coarse || basicMap) {
    if (!thumbnail_) thumbnail_ = std::make_unique<DepthThumbnail>();
    thumbnail_->draw(coarse ? probe::coarseMap(renderer.fitter()) : renderer.shadowMapTexture(), coarse);
    thumbnailValid_ = true;
  }
}

}  // namespace shadowfit
