#version 450 core
// Camera pass: Lambert + hemispherical ambient with per-vertex albedo, shadowed by the light's
// shadow map. In: mesh.vert's outputs. Out: linear colour (the target is sRGB-encoded).
#include "common/frame.glsl"
#include "common/shadow_lookup.glsl"

in VertexOut {
  vec3 wsPosition;
  vec3 wsNormal;
  vec3 albedo;
} fin;

layout(location = 0) out vec4 outColor;

void main() {
  vec3 N = normalize(fin.wsNormal);
  vec3 V = normalize(frame.wsCameraPosition.xyz - fin.wsPosition);
  // Thin geometry is seen from both sides: light the side facing the camera.
  if (dot(N, V) < 0.0) N = -N;
  vec3 L;
  float cone = 1.0;
  if (frame.wsLightDirection.w == 0.0) {
    L = -frame.wsLightDirection.xyz;
  } else {
    L = normalize(frame.wsLightPosition.xyz - fin.wsPosition);
    cone = smoothstep(frame.spotCosines.y, frame.spotCosines.x, dot(-L, frame.wsLightDirection.xyz));
  }
  float NdotL = max(dot(N, L), 0.0);
  float visibility = (NdotL > 0.0 && cone > 0.0) ? shadowVisibility(fin.wsPosition, L, NdotL) : 0.0;
  vec3 ambient = frame.ambient.rgb * (0.75 + 0.25 * N.y);
  vec3 direct = frame.lightRadiance.rgb * (NdotL * cone * visibility);
  outColor = vec4(fin.albedo * (ambient + direct), 1.0);
}
