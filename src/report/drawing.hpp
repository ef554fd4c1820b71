// Small raster operations on Image for the report's figures: rectangles, text (stb_easy_font),
// crops and nearest-neighbour magnification.
#pragma once

#include "report/image.hpp"

#include <glm/glm.hpp>

#include <string>

namespace shadowfit {

struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;  // top-left corner, rows top to bottom
};

Image makeImage(int width, int height, glm::u8vec4 fill);
void fillRect(Image& image, const PixelRect& rect, glm::u8vec4 color);
// An outline `thickness` pixels wide, inside the rectangle.
void strokeRect(Image& image, const PixelRect& rect, glm::u8vec4 color, int thickness);
// Text with its top-left at (x, y), glyphs `scale` pixels per font unit (the font is ~7 units tall).
void drawText(Image& image, int x, int y, const std::string& text, glm::u8vec4 color, int scale);
int textWidth(const std::string& text, int scale);
// The part of `image` under `rect`, each pixel repeated `factor` times along both axes.
Image cropMagnified(const Image& image, const PixelRect& rect, int factor);
// The image shrunk by an integer factor, each output pixel the mean of a factor x factor block.
Image downsample(const Image& image, int factor);
// `inset` copied into `image` with its top-left at (x, y), clipped.
void blit(Image& image, const Image& inset, int x, int y);

}  // namespace shadowfit
