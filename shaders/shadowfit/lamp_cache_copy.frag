#version 450 core
// lamp_cache_copy.vert's quads: the depth of `source` at this texel (restoring from the cache, or
// storing the map's).
#include "shadowfit/bindings.glsl"
layout(binding = SHADOWFIT_LAMP_CACHE_UNIT) uniform sampler2DArray source;  // DEPTH_COMPONENT32F, read by texelFetch

void main() { gl_FragDepth = texelFetch(source, ivec3(gl_FragCoord.xy, 0), 0).r; }
