#version 450 core
#include "shadowfit/caster_depth.glsl"
in float fittedDepth;
void main() { shadowfitWriteCasterDepth(fittedDepth); }
