// The viewer's panel (Dear ImGui): frame time and graph, technique, layers, filter, resolution,
// light, fitting options and bias, animation, camera and sun, GPU time per pass, and the overlays,
// with the light view: the scene fit's light space (its depth map where one exists) and every
// layer's fitted rectangle. It edits the ViewerState; the frame loop acts on it.
#pragma once

#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "view/viewer_state.hpp"

#include <memory>
#include <optional>
#include <vector>

namespace shadowfit {

class DepthThumbnail;

class ViewerPanel {
 public:
  ViewerPanel();
  ~ViewerPanel();
  ViewerPanel(const ViewerPanel&) = delete;
  ViewerPanel& operator=(const ViewerPanel&) = delete;

  // Before the UI frame, after the renderer's frame: the light view's map and layers (GL work,
  // no waiting: the layers arrive a frame or two late).
  void prepare(Renderer& renderer, const ViewerState& state);
  // Inside the UI frame.
  void draw(ViewerState& state, const Scene& scene, const CameraPath& scenePath, glm::ivec2 rendererSize);

 private:
  void drawLightView(const ViewerState& state);
  void drawOverlays(ViewerState& state);  // the inset, heat map, layers and error map switches

  std::unique_ptr<DepthThumbnail> thumbnail_;  // the scene fit's map (S' or basic's)
  bool thumbnailValid_ = false;
  std::optional<std::vector<LightLayer>> layers_;
};

}  // namespace shadowfit
