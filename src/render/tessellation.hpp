// How smooth characters (Catmull-Clark cages) are drawn: their flat cage, ACC patches tessellated
// N times per edge, or with factors from a bound on the distance to the patch in the pass's own
// target (camera pixels, fitted shadow-map texels): --tess flat|N|pixel[:T].
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace shadowfit {

struct Tessellation {
  enum class Mode { Flat, Fixed, Pixel };
  Mode mode = Mode::Pixel;
  int level = 16;          // Fixed: segments per edge, 1..64
  float tolerance = 0.5f;  // Pixel: target pixels (texels) between the patch and its triangles

  bool patches() const { return mode != Mode::Flat; }
};

// "flat", "pixel", "pixel:T" (T the tolerance in target pixels, 0.05..8) or a whole number
// 1..64; nullopt for anything else.
std::optional<Tessellation> parseTessellation(std::string_view text);
std::string toString(const Tessellation& t);

}  // namespace shadowfit
