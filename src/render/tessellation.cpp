#include "render/tessellation.hpp"

#include <charconv>
#include <cstdio>

namespace shadowfit {

std::optional<Tessellation> parseTessellation(std::string_view text) {
  Tessellation t;
  if (text == "flat") {
    t.mode = Tessellation::Mode::Flat;
    return t;
  }
  if (text == "pixel") return t;
  if (text.starts_with("pixel:")) {
    const std::string_view number = text.substr(6);
    float tolerance = 0.0f;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), tolerance);
    if (error != std::errc() || end != number.data() + number.size() || !(tolerance >= 0.05f && tolerance <= 8.0f))
      return std::nullopt;
    t.tolerance = tolerance;
    return t;
  }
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
  if (t.tolerance == Tessellation{}.tolerance) return "pixel";
  char text[32];
  std::snprintf(text, sizeof(text), "pixel:%g", static_cast<double>(t.tolerance));
  return text;
}

}  // namespace shadowfit
