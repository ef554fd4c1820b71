#version 450 core
// Shadow passes and the depth pre-pass: depth is all they write (the shadow pass through
// shadowfit/caster_depth.glsl: the exact linear light depth with SHADOWFIT_LINEAR_DEPTH).
#include "shadowfit/caster_depth.glsl"
#ifdef SHADOW_CASTER
in float fittedLightDepth;
#endif

void main() {
#ifdef SHADOW_CASTER
  shadowfitWriteCasterDepth(fittedLightDepth);
#endif
}
