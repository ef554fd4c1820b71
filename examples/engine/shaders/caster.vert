#version 450 core
// The shadow pass into layer `layer` of the fitted set: the library's crop and light depth.
#include "shadowfit/light_space.glsl"
layout(location = 0) in vec3 inPosition;
layout(location = 1) uniform int layer;
out float fittedDepth;
void main() { gl_Position = shadowfitCasterClip(inPosition, layer, fittedDepth); }
