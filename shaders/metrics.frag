#version 450 core
// Metrics pass (testbed only): per camera pixel, what the ground-truth comparison needs. Same
// inputs, receivers and shadow test (bias included) as shading.frag.
//   outPosition: xyz world position, w = 1 on geometry (0 where the sky was cleared)
//   outNormal:   xyz camera-facing normal, w = 1 + N.L for a receiver (N.L > 0 inside the light), 0 otherwise
//   outShadow:   x the shadow factor (1 lit, 0 shadowed; filtered in between), y texels per pixel
//                r = sqrt(|det J|), J = d(fitted shadow-map texel coordinates) / d(screen pixels)
//                in the layer that served the lookup, z 1 where a layer served it, w that layer
//                (-1 for none)
//   outPrevious: xyz the surface point's world position in the previous frame (PREVIOUS_POSE)
#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "shadowfit/light_space.glsl"
#include "shadowfit/lookup.glsl"

#include "common/mesh_varyings.glsl"
#include "common/alpha_cutout.glsl"
in vec4 baseLightClip;
in vec3 previousWsPosition;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outShadow;
layout(location = 3) out vec4 outPrevious;

void main() {
  // Screen derivatives first, in uniform control flow: a point light's face coordinates are
  // differenced from them below (its faces are six views, not one base projection). Then the
  // cut-out's discard (alpha_cutout.glsl).
  vec3 wsDx = dFdx(mesh.wsPosition), wsDy = dFdy(mesh.wsPosition);
  vec2 baseNdc = baseLightClip.xy / baseLightClip.w;
  vec2 dx = dFdx(baseNdc), dy = dFdy(baseNdc);
  if (alphaCutOut(mesh.texcoord)) discard;
  vec3 N = cameraFacingNormal(mesh.wsNormal, mesh.wsPosition);
  LightSample light = sampleLight(mesh.wsPosition, N);
  bool receiver = isReceiver(light);
  int layer = -1;
  float visibility = 0.0;
  if (receiver) visibility = shadowfitVisibility(mesh.wsPosition, N, light.wsToLight, light.NdotL, layer);
  // Derivatives of the scene-fit coordinates (from the vertex stage, valid in helper invocations);
  // the crop is a scale per axis, so texel coordinates (fitted * 0.5 + 0.5) * res have
  // det J = (res / 2)^2 * scale.x * scale.y * det J_base. A point light's: the served face's
  // coordinates of the neighbouring pixels' positions, taken in that face.
  if (shadowfitIsCube()) {
    int face = layer >= 0 ? shadowfitFaceOfLayer(layer) : shadowfitBaseLight(mesh.wsPosition).face;
    vec2 c = shadowfitBaseLightInFace(mesh.wsPosition, face).coords.xy;
    dx = shadowfitBaseLightInFace(mesh.wsPosition + wsDx, face).coords.xy - c;
    dy = shadowfitBaseLightInFace(mesh.wsPosition + wsDy, face).coords.xy - c;
  }
  float halfResolution = 0.5 * float(textureSize(shadowfitShadowMap, 0).x);
  int densityLayer = max(layer, 0);
  float cropArea = shadowfitLight.layers[densityLayer].cropScale.x * shadowfitLight.layers[densityLayer].cropScale.y;
  float texelsPerPixel = halfResolution * sqrt(abs(dx.x * dy.y - dx.y * dy.x) * cropArea);
  outPosition = vec4(mesh.wsPosition, 1.0);
  outNormal = vec4(N, receiver ? 1.0 + light.NdotL : 0.0);
  outShadow = vec4(visibility, texelsPerPixel, layer >= 0 ? 1.0 : 0.0, float(layer));
  outPrevious = vec4(previousWsPosition, 1.0);
}
