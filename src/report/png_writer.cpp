// PNG output through stb_image_write (Debian libstb-dev); deterministic for identical pixels. And
// the row flip every GL readback needs.
#include "report/image.hpp"
#include "util/atomic_file.hpp"

#include <stb_image_write.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace shadowfit {
namespace {

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<std::uint8_t> encodePng(const Image& image) {
  std::vector<std::uint8_t> png;
  if (stbi_write_png_to_func(appendBytes, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4) == 0)
    png.clear();
  return png;
}

void writePng(const std::string& path, const Image& image) {
  const std::vector<std::uint8_t> png = encodePng(image);
  if (png.empty()) throw IoError("cannot encode PNG for " + path);
  writeFileAtomically(path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

}  // namespace shadowfit
