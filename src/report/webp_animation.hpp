// Animated WebP output of a sequence of Images (libwebpmux's WebPAnimEncoder), lossless so the
// error maps' flat colours stay exact: the report's view of a stretch of frames.
#pragma once

#include "report/image.hpp"

#include <string>
#include <vector>

namespace shadowfit {

// Frames of one size, each shown `frameMs` milliseconds, looping. Throws IoError (one line
// naming the path) when encoding or writing fails, std::invalid_argument for no frames or
// frames of different sizes.
void writeAnimatedWebp(const std::string& path, const std::vector<Image>& frames, int frameMs);

}  // namespace shadowfit
