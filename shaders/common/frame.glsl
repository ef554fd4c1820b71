// Per-frame constants shared by the passes (uniform buffer binding 0). Mirrors
// FrameUniforms in src/render/renderer.cpp; std140, so only vec4 and mat4 members. The light's
// matrices and crop live in the shadowfit light buffer (shadowfit/light_space.glsl).
layout(std140, binding = 0) uniform Frame {
  vec4 wsCameraPosition;
  vec4 wsLightDirection;  // xyz: direction the light travels; w: 0 sun, 1 spot
  vec4 wsLightPosition;   // spot only
  vec4 lightRadiance;     // rgb: colour times intensity
  vec4 spotCosines;       // x: cos(inner half-angle), y: cos(outer half-angle)
  vec4 shadowBias;        // x: constant, y: slope (both in fitted texels); z: 1 = lookups outside
                          // the fitted map fall back to S'; w: S' texel size over the fitted one
  vec4 shadowNormalOffset;  // x: normal offset in fitted texels (scaled by 1 - N.L); y: the blend
                            // band between layers (a fraction of a layer's half width; 0 off)
  vec4 ambient;           // rgb
} frame;
