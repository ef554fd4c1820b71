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
///   LightType        sun, spot, point (toString declared with the enum, in light.hpp)
///
/// Filters have theirs in ShadowFilter::name() / ShadowFilter::parse().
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

/// The value named `name` (one of namesOf<Enum>()); nullopt for anything else. Enum is one of
/// the enums listed above.
template <typename Enum>
std::optional<Enum> fromString(std::string_view name);

/// Every name of Enum, in the enum's order.
template <typename Enum>
std::vector<std::string> namesOf();

}  // namespace shadowfit
