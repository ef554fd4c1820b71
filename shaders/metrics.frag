#version 450 core
// Metrics pass (testbed only): per camera pixel, what the ground-truth comparison needs. Same
// inputs, receivers and shadow test (bias included) as shading.frag.
//   outPosition: xyz world position, w = 1 on geometry (0 where the sky was cleared)
//   outNormal:   xyz camera-facing normal, w = 1 for a receiver (N.L > 0 inside the light)
//   outShadow:   x point-sampled visibility (1 lit, 0 shadowed), y texels per pixel
//                r = sqrt(|det J|), J = d(shadow-map texel coordinates) / d(screen pixels)
#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "common/shadow_lookup.glsl"

in VertexOut {
  vec3 wsPosition;
  vec3 wsNormal;
  vec3 albedo;
} fin;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outShadow;

void main() {
  vec3 N = cameraFacingNormal(fin.wsNormal, fin.wsPosition);
  LightSample light = sampleLight(fin.wsPosition, N);
  bool receiver = isReceiver(light);
  float visibility = receiver ? shadowVisibility(fin.wsPosition, light.wsToLight, light.NdotL) : 0.0;
  // Derivatives in uniform control flow, from the unbiased lookup position.
  vec4 lightClip = frame.lightClipFromWorld * vec4(fin.wsPosition, 1.0);
  vec2 texel = (lightClip.xy / lightClip.w * 0.5 + 0.5) * vec2(textureSize(shadowMap, 0));
  vec2 dx = dFdx(texel), dy = dFdy(texel);
  float texelsPerPixel = sqrt(abs(dx.x * dy.y - dx.y * dy.x));
  outPosition = vec4(fin.wsPosition, 1.0);
  outNormal = vec4(N, receiver ? 1.0 : 0.0);
  outShadow = vec4(visibility, texelsPerPixel, 0.0, 0.0);
}
