// An 8-bit RGBA image, rows top to bottom: what the renderer reads back and the reports and the
// glTF export write (as PNG: report/image.hpp). GL-free.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadowfit {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

// An image from RGBA8 rows read back from OpenGL, which come bottom row first.
inline Image imageFromBottomUpRows(int width, int height, const std::vector<std::uint8_t>& bottomUp) {
  Image image;
  image.width = width;
  image.height = height;
  const std::size_t rowBytes = static_cast<std::size_t>(width) * 4;
  image.rgba.resize(bottomUp.size());
  for (int y = 0; y < height; ++y)
    std::copy_n(&bottomUp[static_cast<std::size_t>(height - 1 - y) * rowBytes], rowBytes,
                &image.rgba[static_cast<std::size_t>(y) * rowBytes]);
  return image;
}

}  // namespace shadowfit
