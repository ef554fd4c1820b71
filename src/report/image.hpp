// PNG output of Images (util/image.hpp).
#pragma once

#include "util/image.hpp"
#include "util/io_error.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace shadowfit {


// Throws IoError (one line naming the path) when the file cannot be written.
void writePng(const std::string& path, const Image& image);
// The PNG file's bytes (for embedding, e.g. a glTF image).
std::vector<std::uint8_t> encodePng(const Image& image);

}  // namespace shadowfit
