#include "view/viewer_window.hpp"

#include "report/image.hpp"
#include "view/viewer.hpp"

#include <epoxy/gl.h>
// GLFW after epoxy: epoxy provides the GL declarations.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <cstdlib>
#include <vector>

namespace shadowfit {
namespace {

std::string lastGlfwError;

bool hasDisplay() {
  for (const char* name : {"DISPLAY", "WAYLAND_DISPLAY"}) {
    const char* v = std::getenv(name);
    if (v && *v) return true;
  }
  return false;
}

ViewerInput& inputOf(GLFWwindow* w) { return *static_cast<ViewerInput*>(glfwGetWindowUserPointer(w)); }

}  // namespace

ViewerWindow::ViewerWindow(int width, int height, bool vsync, ViewerInput& input) {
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
  window_ = glfwCreateWindow(width, height, "shadowfit view", nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw ViewerError("cannot create an OpenGL 4.5 core window (" + lastGlfwError + ")");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(vsync ? 1 : 0);
  glfwSetWindowUserPointer(window_, &input);
  // Ours first: ImGui's backend chains to them, and the handler skips what the panel captures.
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int mods) { inputOf(w).onKey(key, action, mods); });
  glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int) {
    inputOf(w).onMouseButton(button, action);
  });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
    inputOf(w).onCursor(glm::vec2(static_cast<float>(x), static_cast<float>(y)));
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) { inputOf(w).onScroll(static_cast<float>(dy)); });
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 450 core");
}

ViewerWindow::~ViewerWindow() {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window_);
  glfwTerminate();
}

bool ViewerWindow::shouldClose() const { return glfwWindowShouldClose(window_) != 0; }
void ViewerWindow::pollEvents() { glfwPollEvents(); }

glm::ivec2 ViewerWindow::framebufferSize() const {
  glm::ivec2 size(0);
  glfwGetFramebufferSize(window_, &size.x, &size.y);
  return size;
}

void ViewerWindow::beginUi() {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ViewerWindow::endUi() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void ViewerWindow::swapBuffers() { glfwSwapBuffers(window_); }

void ViewerWindow::saveScreenshot(const std::string& path, int width, int height) const {
  std::vector<std::uint8_t> bottomUp(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottomUp.data());
  Image image = imageFromBottomUpRows(width, height, bottomUp);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // the window's alpha means nothing
  writePng(path, image);
}

}  // namespace shadowfit
