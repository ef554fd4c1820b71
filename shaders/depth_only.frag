#version 450 core
// Shadow passes and the depth pre-pass: depth is all they write (the shadow pass through
// shadowfit/caster_depth.glsl: the exact linear light depth with SHADOWFIT_LINEAR_DEPTH), where
// the surface is not cut out.
#include "shadowfit/caster_depth.glsl"
#include "common/mesh_varyings.glsl"
#include "common/alpha_cutout.glsl"
#ifdef SHADOW_CASTER
in float fittedLightDepth;
#endif

void main() {
  if (alphaCutOut(mesh.texcoord)) discard;  // a cut-out casts no shadow and hides nothing
#ifdef SHADOW_CASTER
  shadowfitWriteCasterDepth(fittedLightDepth);
#endif
}
