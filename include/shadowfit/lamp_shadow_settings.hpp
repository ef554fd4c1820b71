/// @file
/// How a ShadowAtlas (shadowfit/shadow_atlas.hpp) shadows many spot and point lights ("lamps"):
/// the rule that places each lamp's views in the map, its size, caching and the fit's keep test,
/// and the rules the settings must keep (findProblem, as for LightFitSettings).
#pragma once

#include <shadowfit/light_fit_settings.hpp>

#include <optional>
#include <string>
#include <string_view>

namespace shadowfit {

/// Where each lamp's shadow lives.
enum class LampShadowRule {
  None,           ///< no lamp shadows
  PerLight,       ///< the peers' per-light maps: every lamp its faces at a fixed size, a layer each
  QuadrantAtlas,  ///< Godot's shadow atlas: slots handed out by screen coverage from four quadrants
  /// the thesis' fit for every lamp at once: one reduction over the camera depth sizes each face's
  /// slot by what the view demands of it, cropped to the pixels it reaches (docs/design/lamps.md)
  FitAtlas,
};
/// "none", "per-light", "atlas", "fit-atlas".
const char* toString(LampShadowRule rule);

/// The lamps' lookup filter by default: pcf3, the best measured at 16 lamps of point, bilinear,
/// pcf3 and pcf5 under every rule (gauss5 ties it at twice the gathers, castano5 loses:
/// docs/design/lamps.md).
inline const ShadowFilter kDefaultLampFilter{ShadowFilter::Kind::Pcf, 3};

/// The lamps' shadow settings (the testbed's `--lamp-technique` entries spell them
/// "fit-atlas\@8192/pcf3+shadowed": docs/reference/techniques.md).
struct LampShadowSettings {
  LampShadowRule rule = LampShadowRule::QuadrantAtlas;  ///< where each lamp's shadow lives
  /// per-light: each map's side; the atlases: the atlas' side (a power of two, 64..16384).
  int resolution = 4096;
  /// A slot that holds the same view as last frame starts from a copy of its static casters'
  /// depth and redraws only the moving ones (Godot, Unity HDRP). Off by default under every rule
  /// (the figures are the same; what it saves depends on the rule: docs/design/lamps.md).
  bool cache = false;
  /// The caller's: each slot draws only the static casters its lamp's reach touches (the testbed
  /// culls so; ShadowAtlas hands every pass its lamp and reach and draws what the caller draws).
  bool cullByReach = true;
  /// fit-atlas, for measuring: its one reduction dispatched once per lamp instead (what N
  /// single-light reductions cost; the figures are the same).
  bool splitReduction = false;
  /// fit-atlas: the thesis' keep test of §3.2 per face, against a coarse S' atlas drawn first: a
  /// face's slot bounds only the pixels S' does not find clearly lit.
  bool keepShadowed = false;
  /// fit-atlas (implied by cache): its slots hold still between frames (snapped crops,
  /// hysteresis) so that a cache can hit.
  bool holdStill = false;
  /// The lookup's filter (shadowfitLampShadow in shadowfit/lamps.glsl): point, bilinear, pcf,
  /// gauss or castano, over the slot's texels along the receiver's plane, as the sun's.
  ShadowFilter filter = kDefaultLampFilter;
  /// The lookup's bias in the slot's texel at the receiver, as the sun's (ShadowBias).
  ShadowBias bias;
  /// Where the lamps' blocks, textures and caster uniforms live (the lamp fields of GpuBindings).
  GpuBindings bindings;
};

/// What is wrong with the settings, naming the field ("resolution": "atlas side must be a power
/// of two in 64..16384, got 5000"), or std::nullopt.
std::optional<SettingsProblem> findProblem(const LampShadowSettings& settings);

/// A lamps' technique written as one entry of the light's grammar (shadowfit/names.hpp),
/// RULE\@SIDE[/FILTER][+FLAG...]: "per-light\@RES", "atlas\@SIDE", "fit-atlas\@SIDE" or "none" (RES,
/// SIDE: powers of two in 64..16384), the lookup's /FILTER (kDefaultLampFilter when left out),
/// then "+cache" (every rule uncached without it), "+nocull", and for fit-atlas "+shadowed",
/// "+still" and "+split". std::nullopt when the entry names no lamp rule (a light's technique,
/// say); throws std::invalid_argument naming the entry and the reason when it names one badly (a
/// size, an unknown, repeated or contradicting flag, a filter).
std::optional<LampShadowSettings> parseLampShadows(std::string_view text);
/// Whether the entry names a lamp rule (per-light, atlas, fit-atlas, none) before its '\@', '/'
/// or '+', whether or not the rest is well formed (what parseLampShadows tells from a light's entry).
bool namesLampRule(std::string_view entry);
/// The settings' rule, side, filter and flags in the spelling parseLampShadows reads (defaults unsaid).
std::string toString(const LampShadowSettings& settings);

}  // namespace shadowfit
