// A replay of key and mouse events for driving the viewer without a person (tests, figures).
// One event per line, `FRAME EVENT [ARGS]`, applied before frame FRAME (counted from 0) is drawn;
// '#' starts a comment:
//   12 key 2                  press and release a key (names: a-z, 0-9, space, tab, escape,
//                             left, right, up, down, enter, f1-f12)
//   12 key-down w / key-up w  hold / release a key (fly with WASD)
//   15 mouse-down left X Y    press a button (left, right, middle) at window pixel (X, Y)
//                             (clamped to +-kMaxScriptPixels)
//   16 mouse-move X Y         move the pointer (drags while a button is down)
//   18 mouse-up left X Y
//   20 scroll 2               scroll wheel steps (positive: in)
//   30 screenshot FILE.png    save the window (UI included) after this frame is drawn
//   40 quit
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace shadowfit {

inline constexpr float kMaxScriptPixels = 1e6f;
inline constexpr std::uint64_t kMaxScriptBytes = 16u << 20;  // a script is a regular file of at most 16 MiB

struct ScriptEvent {
  enum class Type { Key, KeyDown, KeyUp, MouseDown, MouseMove, MouseUp, Scroll, Screenshot, Quit };
  long frame = 0;
  Type type = Type::Quit;
  int key = 0;     // GLFW key code
  int button = 0;  // GLFW mouse button
  glm::vec2 position{0.0f};
  float scroll = 0.0f;
  std::string file;
  int line = 0;
};

// Throws std::runtime_error "FILE:LINE: problem" for a bad line, and for a path that is not a
// regular file of at most kMaxScriptBytes. Events come out sorted by frame
// (stable: same-frame events keep their order).
std::vector<ScriptEvent> loadInputScript(const std::string& path);
std::vector<ScriptEvent> parseInputScript(const std::string& text, const std::string& name);

// GLFW key code for a name of the list above; -1 if unknown.
int keyFromName(const std::string& name);

}  // namespace shadowfit
