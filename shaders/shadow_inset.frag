#version 450 core
// A shadow map's contents drawn into a corner viewport (as in thesis Fig. 3-2; a set's layers side
// by side along the bottom edge): near depths bright, far dark, with a thin frame. In: uv across the inset viewport. Texture unit 1 holds the
// shadow map with comparison off: layer `insetLayer` of the fitted set, or with SINGLE_MAP a plain
// 2D map (S').
#ifdef SINGLE_MAP
layout(binding = 1) uniform sampler2D shadowDepth;
#else
layout(binding = 1) uniform sampler2DArray shadowDepth;
layout(location = 1) uniform int insetLayer;
#endif
layout(location = 0) uniform vec2 insetSizePixels;
// 0: the map holds linear depth (the fitted set); else a perspective map's near / far (the lamps'
// slots, depth 0..1), shown linearised.
layout(location = 2) uniform float insetNearOverFar;

in vec2 uv;
layout(location = 0) out vec4 outColor;

void main() {
  vec2 pixel = uv * insetSizePixels;
  if (any(lessThan(pixel, vec2(2.0))) || any(greaterThan(pixel, insetSizePixels - 2.0))) {
    outColor = vec4(1.0, 1.0, 1.0, 1.0);
    return;
  }
#ifdef SINGLE_MAP
  float depth = texture(shadowDepth, uv).r;
#else
  float depth = texture(shadowDepth, vec3(uv, float(insetLayer))).r;
#endif
  if (insetNearOverFar > 0.0 && depth < 1.0) depth = insetNearOverFar / (1.0 - depth * (1.0 - insetNearOverFar));
  float shade = depth >= 1.0 ? 0.0 : 0.1 + 0.9 * (1.0 - depth);
  outColor = vec4(vec3(shade * shade), 1.0);  // squared: more contrast in the sRGB output
}
