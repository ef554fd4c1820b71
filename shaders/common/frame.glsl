// Per-frame constants shared by the passes (uniform buffer binding 0). Mirrors
// FrameUniforms in src/render/renderer.cpp; std140, so only vec4 and mat4 members.
layout(std140, binding = 0) uniform Frame {
  mat4 cameraClipFromWorld;
  mat4 lightClipFromWorld;
  vec4 wsCameraPosition;
  vec4 wsLightDirection;  // xyz: direction the light travels; w: 0 sun, 1 spot
  vec4 wsLightPosition;   // spot only
  vec4 lightRadiance;     // rgb: colour times intensity
  vec4 spotCosines;       // x: cos(inner half-angle), y: cos(outer half-angle)
  vec4 shadowTexel;       // x: texel size at distance 0, y: per unit of light distance,
                          // z: constant bias, w: slope bias (both in texels)
  vec4 ambient;           // rgb
} frame;
