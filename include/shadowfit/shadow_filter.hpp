/// @file
/// Post-filters of the shadow comparison (thesis §4.3), as the lookup GLSL
/// (shaders/shadowfit/filters.glsl) implements them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace shadowfit {

/// The lookup's post-filter: a kind and a footprint (LightFitSettings::filter).
struct ShadowFilter {
  /// Castano: the hardware-bilinear kernels of The Witness, 5 x 5 from 9 taps, 7 x 7 from 16.
  enum class Kind {
    Point,     ///< one comparison
    Bilinear,  ///< 2 x 2 comparisons, bilinearly weighted (textureGather)
    Pcf,       ///< N x N comparisons, box-weighted
    Gaussian,  ///< N x N comparisons, Gaussian-weighted
    Castano,   ///< N x N from hardware-filtered comparisons
    /// percentage-closer soft shadows: a blocker search and a penumbra sized in world units by
    /// the light's size (Light::size), then a PCF of that radius (shaders/shadowfit/pcss.glsl)
    Pcss,
    /// exponential variance shadow maps: the set's moments blurred by a 7 x 7 Gaussian, one
    /// bilinear read and a Chebyshev bound (shaders/shadowfit/evsm.glsl); leaks where casters
    /// overlap, cut by LightFitSettings::evsmBleed
    Evsm,
  };
  Kind kind = Kind::Point;  ///< which filter
  int size = 1;  ///< N of an N x N footprint (odd, 3..9; 5 or 7 for Castano); 1 otherwise

  /// "point", "bilinear", "pcf3".."pcf9", "gauss3".."gauss9", "castano5", "castano7", "pcss", "evsm".
  std::string name() const;
  /// The filter of a name(); nullopt for any other text.
  static std::optional<ShadowFilter> parse(const std::string& name);
  /// Every name parse() accepts.
  static std::vector<std::string> names();
  /// Texels the footprint reaches beyond the sample's own texel (0 for point): the bias grows with
  /// it, and a fitted crop keeps one more texel than this to spare. pcss's reach is in world
  /// units; its crops keep 8 texels (a penumbra wider than that at a crop's edge loses casters).
  float radiusTexels() const;
  /// GLSL defines for the lookup: SHADOWFIT_FILTER_SIZE (0 = point), SHADOWFIT_FILTER_GAUSSIAN and
  /// SHADOWFIT_FILTER_CASTANO, SHADOWFIT_FILTER_PCSS, SHADOWFIT_FILTER_EVSM.
  std::string glslDefines() const;
};

}  // namespace shadowfit
