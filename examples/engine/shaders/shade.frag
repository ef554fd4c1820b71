#version 450 core
// Lambert under the sun, shadowed by the fitter's lookup, and 16 lamps lit the engine's way,
// each shadowed by the atlas's lookup. The second target records, per lamp k, bit 2k "receives
// the lamp" and bit 2k + 1 "the lookup says shadowed", for the example's check against rays.
#include "shadowfit/lookup.glsl"
#include "shadowfit/lamps.glsl"
#define EXAMPLE_LAMPS 16
in vec3 wsPosition;
in vec3 wsNormal;
layout(location = 2) uniform vec3 wsToLight;
layout(location = 3) uniform vec4 lampPositionRange[EXAMPLE_LAMPS];  // xyz position, w range
layout(location = 19) uniform vec4 lampDirectionCos[EXAMPLE_LAMPS];  // spot: xyz direction, w cos(outer half-angle); point: w -2
layout(location = 35) uniform int lampShadow[EXAMPLE_LAMPS];         // ShadowAtlas::shaderIndex
layout(location = 0) out vec4 color;
layout(location = 1) out uint lampBits;

vec3 lampsLight(vec3 n) {
  vec3 sum = vec3(0.0);
  uint bits = 0u;
  for (int k = 0; k < EXAMPLE_LAMPS; ++k) {
    vec3 d = lampPositionRange[k].xyz - wsPosition;
    float dist = length(d);
    vec3 l = d / max(dist, 1e-6);
    float NdotL = dot(n, l);
    bool inCone = dot(-l, lampDirectionCos[k].xyz) > lampDirectionCos[k].w;
    if (dist >= lampPositionRange[k].w || NdotL <= 0.0 || !inCone) continue;
    float lit = shadowfitLampShadow(lampShadow[k], wsPosition, n);
    bits |= (1u << (2 * k)) | (lit < 0.5 ? 1u << (2 * k + 1) : 0u);
    float x = dist / lampPositionRange[k].w;
    float window = clamp(1.0 - x * x * x * x, 0.0, 1.0);
    sum += vec3(1.0, 0.85, 0.6) * (0.5 * NdotL * window * window / max(dist * dist, 0.01) * lit);
  }
  lampBits = bits;
  return sum;
}

void main() {
  vec3 n = normalize(wsNormal);
  float NdotL = dot(n, wsToLight);
  int servingLayer;  // which layer answered (unused here)
  float lit = NdotL > 0.0 ? shadowfitVisibility(wsPosition, n, wsToLight, NdotL, servingLayer) : 0.0;  // facing away: unlit, no lookup
  vec3 albedo = wsPosition.y > 0.01 ? vec3(0.8, 0.3, 0.2) : vec3(0.7);  // the box, the ground
  color = vec4(albedo * (0.2 + 0.6 * max(NdotL, 0.0) * lit + lampsLight(n)), 1.0);
}
