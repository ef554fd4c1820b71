// Per-frame constants shared by the passes (uniform buffer binding 0). Mirrors
// FrameUniforms in src/render/frame_uniforms.hpp; std140, so only vec4 and mat4 members. The light's
// matrices, crops and the lookup's bias live in the shadowfit light buffer (shadowfit/light_space.glsl).
layout(std140, binding = 0) uniform Frame {
  vec4 wsCameraPosition;
  vec4 wsLightDirection;  // xyz: direction the light travels; w: 0 sun, 1 spot, 2 point
  vec4 wsLightPosition;   // spot and point
  vec4 lightRadiance;     // rgb: colour times intensity
  vec4 spotCosines;       // x: cos(inner half-angle), y: cos(outer half-angle)
  vec4 ambient;           // rgb
} frame;
