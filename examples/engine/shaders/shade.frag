#version 450 core
// Lambert under the sun, shadowed by the library's lookup.
#include "shadowfit/lookup.glsl"
in vec3 wsPosition;
in vec3 wsNormal;
layout(location = 2) uniform vec3 wsToLight;
out vec4 color;
void main() {
  vec3 n = normalize(wsNormal);
  float NdotL = dot(n, wsToLight);
  int servingLayer;  // which layer answered (unused here)
  float lit = NdotL > 0.0 ? shadowfitVisibility(wsPosition, n, wsToLight, NdotL, servingLayer) : 0.0;  // facing away: unlit, no lookup
  vec3 albedo = wsPosition.y > 0.01 ? vec3(0.8, 0.3, 0.2) : vec3(0.7);  // the box, the ground
  color = vec4(albedo * (0.2 + 0.8 * max(NdotL, 0.0) * lit), 1.0);
}
