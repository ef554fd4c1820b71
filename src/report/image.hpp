// An 8-bit RGBA image, rows top to bottom, and PNG output.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadowfit {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4

  const std::uint8_t* pixel(int x, int y) const { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
};

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws IoError (one line naming the path) when the file cannot be written.
void writePng(const std::string& path, const Image& image);
// The PNG file's bytes (for embedding, e.g. a glTF image).
std::vector<std::uint8_t> encodePng(const Image& image);
// An image from RGBA8 rows read back from OpenGL, which come bottom row first.
Image imageFromBottomUpRows(int width, int height, const std::vector<std::uint8_t>& bottomUp);

}  // namespace shadowfit
