// Post-filters of the shadow comparison (thesis §4.3), as the lookup GLSL
// (shaders/shadowfit/filters.glsl) implements them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace shadowfit {

struct ShadowFilter {
  enum class Kind { Point, Bilinear, Pcf, Gaussian };
  Kind kind = Kind::Point;
  int size = 1;  // N of an N x N footprint (odd, 3..9) for Pcf and Gaussian; 1 otherwise

  // "point", "bilinear", "pcf3".."pcf9", "gauss3".."gauss9".
  std::string name() const;
  static std::optional<ShadowFilter> parse(const std::string& name);
  static std::vector<std::string> names();
  // Texels the footprint reaches beyond the sample's own texel (0 for point): the bias grows with it.
  float radiusTexels() const;
  // GLSL defines for the lookup: SHADOWFIT_FILTER_SIZE (0 = point) and SHADOWFIT_FILTER_GAUSSIAN.
  std::string glslDefines() const;
};

}  // namespace shadowfit
