/// @file
/// The names of the settings' values, written once: the testbed's command line, viewer, bench and
/// JSON all spell them from here (and an engine's config files may too).
///
///   FitTechnique     basic, fit-visible, fit-shadowed, csm, fit-counted, lispsm
///   ControlSource    texture, depth
///   Reduction        gpu, gpu-single-group, cpu
///   DepthRange       scene, tight
///   LightDepth       projective, linear
///   OutsideFit       lit, coarse
///   KeepTest         nine, min-map
///   KeepPlane        receiver, flat
///   PartitionLayout  depth, tiles, adaptive, auto
///   Stabilize        off, snap
///   CoarsePass       always, auto
///   LightType        sun, spot, point (toString declared with the enum, in light.hpp)
///
/// Filters have theirs in ShadowFilter::name() / ShadowFilter::parse(). A light's whole technique
/// is one entry, TECH\@[Kx]RES[/FILTER][+FLAG...] (parseTechniqueEntry); the lamps' are entries of
/// the same grammar (parseLampShadows, shadowfit/lamp_shadow_settings.hpp).
#pragma once

#include <shadowfit/light_fit_settings.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shadowfit {

/// The name of a value (toString(FitTechnique) is declared with the enum).
const char* toString(ControlSource value);
/// The name of a value.
const char* toString(Reduction value);
/// The name of a value.
const char* toString(DepthRange value);
/// The name of a value.
const char* toString(LightDepth value);
/// The name of a value.
const char* toString(OutsideFit value);
/// The name of a value.
const char* toString(PartitionLayout value);
/// The name of a value.
const char* toString(KeepTest value);
/// The name of a value.
const char* toString(KeepPlane value);
/// The name of a value.
const char* toString(Stabilize value);
/// The name of a value.
const char* toString(CoarsePass value);

/// The value named `name` (one of namesOf<Enum>()); nullopt for anything else. Enum is one of
/// the enums listed above.
template <typename Enum>
std::optional<Enum> fromString(std::string_view name);

/// Every name of Enum, in the enum's order.
template <typename Enum>
std::vector<std::string> namesOf();

/// One light's technique written as one entry, TECH\@[Kx]RES[/FILTER][+FLAG...]: e.g. "basic\@2048",
/// "fit-shadowed\@4x1024/pcf5", "fit-shadowed\@2048+warp" (docs/reference/techniques.md).
struct TechniqueEntry {
  FitTechnique technique = FitTechnique::SceneBounds;  ///< TECH: one of namesOf<FitTechnique>()
  int partitions = 1;            ///< K (1..kMaxPartitions; 1 when left out): a point light's per cube face
  int shadowResolution = 2048;   ///< RES: a power of two in 64..16384, per layer
  ShadowFilter filter;           ///< /FILTER (ShadowFilter::names(); point when left out)
  std::optional<Stabilize> stabilize;  ///< +snap or +nosnap; nullopt: LightFitSettings' default
  /// fit-shadowed's +coarse-auto or +coarse-always (ResearchSettings::coarsePass); nullopt: the settings'
  std::optional<CoarsePass> coarsePass;
  bool warp = false;                   ///< +warp: the fit inside LiSPSM's warp (LightFitSettings::warp)
  /// The flags this grammar leaves to the caller, without their '+', in order (the testbed's
  /// caster passes: +per-layer, +layered, +culled).
  std::vector<std::string> callerFlags;

  /// The entry that writes `settings`' technique, layers, resolution and filter, and their
  /// stabilizer, warp and coarse pass where not the defaults (appliedTo's inverse).
  static TechniqueEntry of(const LightFitSettings& settings);
  /// `settings` with the entry's fields written into it (technique, partitions, resolution, filter,
  /// and stabilize, warp and the coarse pass where the entry names them).
  LightFitSettings appliedTo(LightFitSettings settings) const;
  /// The canonical spelling: K only above 1, the filter only when not point, the named flags in
  /// the order stabilize, warp, coarse pass, then the caller's.
  std::string text() const;
};

/// RES of an entry: a power of two in 64..16384 written in one spelling (digits only, no leading
/// zero); std::nullopt for anything else.
std::optional<int> parseShadowResolution(std::string_view text);

/// The entry `text` parsed; a flag in `callerFlags` (without '+') is the caller's to read.
/// Throws std::invalid_argument with one line naming the entry and what is wrong with it (an
/// unknown technique, filter or flag, a resolution that is no power of two in 64..16384, a layer
/// count outside 1..kMaxPartitions, a repeated or contradicting flag).
TechniqueEntry parseTechniqueEntry(std::string_view text, const std::vector<std::string>& callerFlags = {});

}  // namespace shadowfit
