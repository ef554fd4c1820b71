#include "report/drawing.hpp"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace shadowfit {
namespace {

void setPixel(Image& image, int x, int y, glm::u8vec4 c) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* p = &image.rgba[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) + static_cast<std::size_t>(x)) * 4];
  p[0] = c.x;
  p[1] = c.y;
  p[2] = c.z;
  p[3] = c.w;
}

}  // namespace

Image makeImage(int width, int height, glm::u8vec4 fill) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    image.rgba[i] = fill.x;
    image.rgba[i + 1] = fill.y;
    image.rgba[i + 2] = fill.z;
    image.rgba[i + 3] = fill.w;
  }
  return image;
}

void fillRect(Image& image, const PixelRect& rect, glm::u8vec4 color) {
  for (int y = rect.y; y < rect.y + rect.height; ++y)
    for (int x = rect.x; x < rect.x + rect.width; ++x) setPixel(image, x, y, color);
}

void strokeRect(Image& image, const PixelRect& r, glm::u8vec4 color, int t) {
  fillRect(image, {r.x, r.y, r.width, t}, color);
  fillRect(image, {r.x, r.y + r.height - t, r.width, t}, color);
  fillRect(image, {r.x, r.y, t, r.height}, color);
  fillRect(image, {r.x + r.width - t, r.y, t, r.height}, color);
}

void drawText(Image& image, int x, int y, const std::string& text, glm::u8vec4 color, int scale) {
  // stb_easy_font emits axis-aligned quads (4 vertices of 16 bytes) in font units.
  std::vector<char> text0(text.begin(), text.end());
  text0.push_back('\0');
  std::vector<char> buffer(text.size() * 270 + 64);
  const int quads = stb_easy_font_print(0.0f, 0.0f, text0.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
  const auto* v = reinterpret_cast<const float*>(buffer.data());
  for (int q = 0; q < quads; ++q) {
    const float* quad = v + q * 16;  // 4 vertices x (x, y, z, rgba-as-float)
    const float x0 = quad[0], y0 = quad[1], x1 = quad[8], y1 = quad[9];
    fillRect(image,
             {x + static_cast<int>(std::lround(x0 * static_cast<float>(scale))),
              y + static_cast<int>(std::lround(y0 * static_cast<float>(scale))),
              static_cast<int>(std::lround((x1 - x0) * static_cast<float>(scale))),
              static_cast<int>(std::lround((y1 - y0) * static_cast<float>(scale)))},
             color);
  }
}

int textWidth(const std::string& text, int scale) {
  std::vector<char> text0(text.begin(), text.end());
  text0.push_back('\0');
  return stb_easy_font_width(text0.data()) * scale;
}

Image cropMagnified(const Image& image, const PixelRect& rect, int factor) {
  Image out = makeImage(rect.width * factor, rect.height * factor, {0, 0, 0, 255});
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const int sx = std::clamp(rect.x + x / factor, 0, image.width - 1);
      const int sy = std::clamp(rect.y + y / factor, 0, image.height - 1);
      const std::uint8_t* p = image.pixel(sx, sy);
      setPixel(out, x, y, {p[0], p[1], p[2], p[3]});
    }
  return out;
}

Image downsample(const Image& image, int factor) {
  factor = std::max(1, factor);
  Image out = makeImage(image.width / factor, image.height / factor, {0, 0, 0, 255});
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int j = 0; j < factor; ++j)
        for (int i = 0; i < factor; ++i) {
          const std::uint8_t* p = image.pixel(x * factor + i, y * factor + j);
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
        }
      const int n = factor * factor;
      setPixel(out, x, y,
               {static_cast<std::uint8_t>(sum[0] / n), static_cast<std::uint8_t>(sum[1] / n),
                static_cast<std::uint8_t>(sum[2] / n), static_cast<std::uint8_t>(sum[3] / n)});
    }
  return out;
}

void blit(Image& image, const Image& inset, int x, int y) {
  for (int j = 0; j < inset.height; ++j)
    for (int i = 0; i < inset.width; ++i) {
      const std::uint8_t* p = inset.pixel(i, j);
      setPixel(image, x + i, y + j, {p[0], p[1], p[2], p[3]});
    }
}

}  // namespace shadowfit
