// The library's depth samplers, made in one place: raw nearest fetches for its own passes, and the
// lookup's three (comparison, raw for the filters, linear comparison for Castano's kernels). The
// lookup's clamp to a far border (depth 1): a footprint that reaches past the map reads "lit",
// never the edge texel repeated (which, compared against a sloped receiver's plane, drew dotted
// false shadows along layer edges under GL_CLAMP_TO_EDGE).
#pragma once

#include "gl/gl_handles.hpp"

namespace shadowfit {

enum class DepthSampling {
  RawNearest,      // no comparison, nearest, clamped to the edge (the library's compute passes)
  LookupCompare,   // GL_COMPARE_REF_TO_TEXTURE, GL_LEQUAL, nearest, far border
  LookupRaw,       // no comparison, nearest, far border (the filters' gathers)
  LookupLinear,    // comparison with GL_LINEAR, far border (Castano's kernels)
};

gl::Sampler makeDepthSampler(DepthSampling sampling);

}  // namespace shadowfit
