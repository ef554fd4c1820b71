// The viewer's window: GLFW with an OpenGL 4.5 core context, Dear ImGui on it, input forwarded to
// a handler, and screenshots of what was drawn. Throws ViewerError (one line) when no window can
// be opened.
#pragma once

#include <glm/glm.hpp>

#include <string>

struct GLFWwindow;

namespace shadowfit {

class ViewerInput {
 public:
  virtual ~ViewerInput() = default;
  virtual void onKey(int key, int action, int mods) = 0;
  virtual void onMouseButton(int button, int action) = 0;
  virtual void onCursor(const glm::vec2& position) = 0;
  virtual void onScroll(float steps) = 0;
};

class ViewerWindow {
 public:
  // `vsync` off for driven runs, which must not wait for the display. `input` outlives the window.
  ViewerWindow(int width, int height, bool vsync, ViewerInput& input);
  ~ViewerWindow();
  ViewerWindow(const ViewerWindow&) = delete;
  ViewerWindow& operator=(const ViewerWindow&) = delete;

  bool shouldClose() const;
  void pollEvents();
  glm::ivec2 framebufferSize() const;
  // ImGui's frame: begin, then the panel's calls, then end (draws it over the framebuffer).
  void beginUi();
  void endUi();
  void swapBuffers();
  // The back buffer as drawn so far, as a PNG.
  void saveScreenshot(const std::string& path, int width, int height) const;

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace shadowfit
