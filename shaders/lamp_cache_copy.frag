#version 450 core
// lamp_cache_copy.vert's quads: the depth of `source` at this texel (restoring from the cache, or
// storing the map's), or the far plane (restoring a slot that missed: its clear).
layout(binding = 12) uniform sampler2DArray source;  // DEPTH_COMPONENT32F, read by texelFetch
layout(location = 0) uniform int storing;
flat in int fromCache;

void main() {
  bool copied = storing != 0 || fromCache != 0;
  gl_FragDepth = copied ? texelFetch(source, ivec3(gl_FragCoord.xy, 0), 0).r : 1.0;
}
