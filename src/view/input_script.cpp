#include "view/input_script.hpp"

#include "asset/gltf_document.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace shadowfit {

int keyFromName(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  for (int n = 1; n <= 12; ++n) {
    char function[4];
    std::snprintf(function, sizeof(function), "f%d", n);
    if (name == function) return GLFW_KEY_F1 + n - 1;
  }
  static const std::pair<const char*, int> named[] = {
      {"space", GLFW_KEY_SPACE}, {"tab", GLFW_KEY_TAB},   {"escape", GLFW_KEY_ESCAPE}, {"enter", GLFW_KEY_ENTER},
      {"left", GLFW_KEY_LEFT},   {"right", GLFW_KEY_RIGHT}, {"up", GLFW_KEY_UP},       {"down", GLFW_KEY_DOWN}};
  for (const auto& [n, key] : named)
    if (name == n) return key;
  return -1;
}

std::vector<ScriptEvent> parseInputScript(const std::string& text, const std::string& name) {
  std::vector<ScriptEvent> events;
  std::istringstream lines(text);
  std::string line;
  for (int number = 1; std::getline(lines, line); ++number) {
    line = line.substr(0, line.find('#'));
    std::istringstream words(line);
    std::string first;
    if (!(words >> first)) continue;
    auto fail = [&](const std::string& problem) {
      throw std::runtime_error(name + ":" + std::to_string(number) + ": " + problem);
    };
    ScriptEvent e;
    e.line = number;
    try {
      std::size_t used = 0;
      e.frame = std::stol(first, &used);
      if (used != first.size() || e.frame < 0) throw std::invalid_argument(first);
    } catch (const std::exception&) {
      fail("expected a frame number, got '" + first + "'");
    }
    std::string type;
    if (!(words >> type)) fail("missing event after the frame number");
    auto readKey = [&] {
      std::string key;
      if (!(words >> key) || (e.key = keyFromName(key)) < 0) fail("unknown key '" + key + "'");
    };
    auto readButton = [&] {
      std::string b;
      words >> b;
      if (b == "left") e.button = GLFW_MOUSE_BUTTON_LEFT;
      else if (b == "right") e.button = GLFW_MOUSE_BUTTON_RIGHT;
      else if (b == "middle") e.button = GLFW_MOUSE_BUTTON_MIDDLE;
      else fail("unknown mouse button '" + b + "' (left, right, middle)");
    };
    auto readPosition = [&] {
      if (!(words >> e.position.x >> e.position.y) || !std::isfinite(e.position.x) || !std::isfinite(e.position.y))
        fail("expected X Y window pixels");
      // Far beyond any window: clamped, so that a drag stays a finite turn.
      e.position = glm::clamp(e.position, glm::vec2(-kMaxScriptPixels), glm::vec2(kMaxScriptPixels));
    };
    if (type == "key") e.type = ScriptEvent::Type::Key, readKey();
    else if (type == "key-down") e.type = ScriptEvent::Type::KeyDown, readKey();
    else if (type == "key-up") e.type = ScriptEvent::Type::KeyUp, readKey();
    else if (type == "mouse-down") e.type = ScriptEvent::Type::MouseDown, readButton(), readPosition();
    else if (type == "mouse-up") e.type = ScriptEvent::Type::MouseUp, readButton(), readPosition();
    else if (type == "mouse-move") e.type = ScriptEvent::Type::MouseMove, readPosition();
    else if (type == "scroll") {
      e.type = ScriptEvent::Type::Scroll;
      if (!(words >> e.scroll) || !std::isfinite(e.scroll)) fail("expected scroll steps");
    } else if (type == "screenshot") {
      e.type = ScriptEvent::Type::Screenshot;
      if (!(words >> e.file)) fail("expected a file name");
    } else if (type == "quit") {
      e.type = ScriptEvent::Type::Quit;
    } else {
      fail("unknown event '" + type + "'");
    }
    std::string extra;
    if (words >> extra) fail("unexpected '" + extra + "'");
    events.push_back(e);
  }
  std::stable_sort(events.begin(), events.end(), [](const ScriptEvent& a, const ScriptEvent& b) { return a.frame < b.frame; });
  return events;
}

std::vector<ScriptEvent> loadInputScript(const std::string& path) {
  // As scene files: a regular file of bounded size (not /dev/zero, not a FIFO that never ends).
  std::vector<std::uint8_t> bytes;
  try {
    bytes = readRegularFile(path, kMaxScriptBytes);
  } catch (const AssetError& e) {
    throw std::runtime_error(std::string("script: ") + e.what());
  }
  return parseInputScript(std::string(bytes.begin(), bytes.end()), path);
}

}  // namespace shadowfit
