// An engine shader's source made ready for the driver (LightFitter::preprocess and
// ShadowAtlas::preprocess): the library's defines after `#version`, its `#include "shadowfit/..."`
// files expanded from the embedded copies, other includes through the engine's resolver.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace shadowfit {

using EngineIncludeResolver = std::function<std::optional<std::string>(std::string_view name)>;

// Throws std::invalid_argument "WHO: ..." for an unknown shadowfit/ file or a source without #version.
std::string preprocessEngineSource(std::string_view source, std::string_view defines, const EngineIncludeResolver& engineIncludes,
                                   const char* who);

}  // namespace shadowfit
