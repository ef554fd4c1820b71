#version 450 core
// Camera pass: Lambert + hemispherical ambient with per-vertex albedo, shadowed by the light's
// shadow map. In: mesh.vert's outputs. Out: linear colour (the target is sRGB-encoded).
#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "shadowfit/light_space.glsl"
#include "common/shadow_lookup.glsl"

in VertexOut {
  vec3 wsPosition;
  vec3 wsNormal;
  vec3 albedo;
} fin;

layout(location = 0) out vec4 outColor;

void main() {
  vec3 N = cameraFacingNormal(fin.wsNormal, fin.wsPosition);
  LightSample light = sampleLight(fin.wsPosition, N);
  bool served;
  float visibility = isReceiver(light) ? shadowVisibility(fin.wsPosition, N, light.wsToLight, light.NdotL, served) : 0.0;
  vec3 ambient = frame.ambient.rgb * (0.75 + 0.25 * N.y);
  vec3 direct = frame.lightRadiance.rgb * (light.NdotL * light.cone * visibility);
  outColor = vec4(fin.albedo * (ambient + direct), 1.0);
}
