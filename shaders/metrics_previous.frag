#version 450 core
// Metrics pass, second draw (testbed only): the previous frame's shadow test at the surface point
// each pixel shows now, at that point's previous position (PREVIOUS_POSE), with the previous
// frame's light buffer and shadow-map set bound in place of this frame's. Drawn with GL_EQUAL over
// the first draw's depth, so it runs once per visible pixel. Out: x the previous frame's shadow
// factor, y 1 where the point was a receiver there.
#include "common/frame.glsl"
#include "common/lighting.glsl"
#include "shadowfit/light_space.glsl"
#include "shadowfit/lookup.glsl"

in vec3 previousWsPosition;
in vec3 previousWsNormal;

layout(location = 0) out vec4 outPreviousShadow;

void main() {
  vec3 N = cameraFacingNormal(previousWsNormal, previousWsPosition);
  LightSample light = sampleLight(previousWsPosition, N);
  bool receiver = isReceiver(light);
  int layer = -1;
  float visibility = 0.0;
  if (receiver) visibility = shadowfitVisibility(previousWsPosition, N, light.wsToLight, light.NdotL, layer);
  outPreviousShadow = vec4(visibility, receiver ? 1.0 : 0.0, 0.0, 1.0);
}
