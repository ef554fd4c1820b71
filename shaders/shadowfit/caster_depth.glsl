// The fragment side of a shadow pass (the vertex side is shadowfitCasterClip in light_space.glsl).
// With SHADOWFIT_LINEAR_DEPTH (LightDepth::Linear, thesis §3.3; LightFitter::glslDefines() sets it)
// the caster writes the exact cropped linear light depth that shadowfitCasterClip returned as a
// varying, instead of the rasterizer's screen-space interpolation of z_l * w / w. With tight depth
// (thesis §3.4) the engine enables GL_DEPTH_CLAMP for the pass: casters in front of the near plane
// are then pancaked onto it (clamped, gl_FragDepth included), not clipped.
#ifndef SHADOWFIT_CASTER_DEPTH_GLSL
#define SHADOWFIT_CASTER_DEPTH_GLSL
void shadowfitWriteCasterDepth(float fittedDepth) {
#ifdef SHADOWFIT_LINEAR_DEPTH
  gl_FragDepth = fittedDepth;
#endif
}
#endif
