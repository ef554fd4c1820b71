#include "render/tessellation.hpp"

#include <charconv>

namespace shadowfit {

std::optional<Tessellation> parseTessellation(std::string_view text) {
  Tessellation t;
  if (text == "flat") {
    t.mode = Tessellation::Mode::Flat;
    return t;
  }
  if (text == "pixel") return t;
  int level = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), level);
  if (error != std::errc() || end != text.data() + text.size() || level < 1 || level > 64) return std::nullopt;
  t.mode = Tessellation::Mode::Fixed;
  t.level = level;
  return t;
}

std::string toString(const Tessellation& t) {
  switch (t.mode) {
    case Tessellation::Mode::Flat: return "flat";
    case Tessellation::Mode::Fixed: return std::to_string(t.level);
    case Tessellation::Mode::Pixel: break;
  }
  return "pixel";
}

}  // namespace shadowfit
