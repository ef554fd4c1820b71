/// @file
/// shadowfit's version, as set in CMakeLists.txt.
#pragma once

namespace shadowfit {

/// "MAJOR.MINOR.PATCH"
const char* version();

}  // namespace shadowfit
