// PNG output through stb_image_write (Debian libstb-dev); deterministic for identical pixels.
#include "report/image.hpp"

#include <stb_image_write.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace shadowfit {
namespace {

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<char>*>(context);
  const char* bytes = static_cast<const char*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

void writePng(const std::string& path, const Image& image) {
  std::vector<char> png;
  if (stbi_write_png_to_func(appendBytes, &png, image.width, image.height, 4, image.rgba.data(), image.width * 4) == 0)
    throw IoError("cannot encode PNG for " + path);
  std::ofstream out(path, std::ios::binary);
  if (out) out.write(png.data(), static_cast<std::streamsize>(png.size()));
  if (!out) throw IoError("cannot write " + path + ": " + std::strerror(errno));
}

}  // namespace shadowfit
