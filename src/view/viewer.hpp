// `shadowfit view`: an interactive window (GLFW, OpenGL 4.5 core, Dear ImGui) on the testbed
// renderer. Technique, fitting options, filter, shadow resolution and light switch live; the
// animation plays, pauses and scrubs; the camera follows the scene's path, orbits or flies; the
// panel shows per-pass GPU times and a frame-time graph; overlays show the shadow-map inset with
// the fitted rectangle, the texels-per-pixel heat map and, on request, the error map against
// ray-traced truth. --frames, --screenshot and --script drive it without a person.
#pragma once

#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "view/input_script.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace shadowfit {

// No display, no GLFW, no OpenGL 4.5 window: one line for the user, exit code 1.
class ViewerError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ViewerOptions {
  int width = 1280;  // window size in screen coordinates
  int height = 720;
  RenderSettings render;  // the starting technique, filter, shadow resolution, light, options
  double startTime = 0.0;
  long frames = -1;         // quit after this many frames (-1: until closed)
  double stepSeconds = 1.0 / 30.0;  // animation time per frame of a driven run (--frames or a script)
  std::string screenshot;   // PNG of the last frame, panel included
  std::vector<ScriptEvent> script;
};

struct ViewerSummary {
  long frames = 0;
  double seconds = 0.0;  // wall time of the frame loop
  double meanFrameMs = 0.0;
};

// Opens the window and runs until it is closed, Escape, --frames or a script's quit.
ViewerSummary runViewer(Scene scene, const ViewerOptions& options);

}  // namespace shadowfit
