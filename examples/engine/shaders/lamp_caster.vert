#version 450 core
// A lamp's caster draw (ShadowAtlas::drawCasters): into the pass's slot, placed and clipped by the
// library (the pass's bind() sets which slot).
#include "shadowfit/lamp_caster.glsl"
layout(location = 0) in vec3 inPosition;
void main() { gl_Position = shadowfitLampCasterPosition(inPosition); }
