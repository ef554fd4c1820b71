#version 450 core
// Camera pass: Lambert + hemispherical ambient, shadowed by the light's shadow map (and with LAMPS
// the scene's lamps, each shadowed in its slot). Albedo is the
// vertex albedo times the material's base colour (factor and sRGB texture, bound per draw by
// SceneGpu). In: mesh.vert's outputs. Out: linear colour (the target is sRGB-encoded).
#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "shadowfit/light_space.glsl"
#include "shadowfit/lookup.glsl"
#include "shadowfit/lamps.glsl"

#include "common/mesh_varyings.glsl"
#include "common/alpha_cutout.glsl"

layout(location = 0) out vec4 outColor;

void main() {
  if (alphaCutOut(mesh.texcoord)) discard;
  vec3 N = cameraFacingNormal(mesh.wsNormal, mesh.wsPosition);
  LightSample light = sampleLight(mesh.wsPosition, N);
  int layer;
  float visibility = isReceiver(light) ? shadowfitVisibility(mesh.wsPosition, N, light.wsToLight, light.NdotL, layer) : 0.0;
  vec3 ambient = frame.ambient.rgb * (0.75 + 0.25 * N.y);
  vec3 direct = frame.lightRadiance.rgb * (light.NdotL * light.cone * visibility);
#ifdef LAMPS
  direct += lampsRadiance(mesh.wsPosition, N);  // Scene::lights, each with its shadow
#endif
  vec3 albedo = mesh.albedo * baseColorFactor.rgb * texture(baseColorTexture, mesh.texcoord).rgb;
  outColor = vec4(albedo * (ambient + direct), 1.0);
}
