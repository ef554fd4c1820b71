#version 450 core
// Shadow passes and the depth pre-pass: depth is all they write. With SHADOWFIT_LINEAR_DEPTH
// (thesis §3.3) the shadow pass writes the exact cropped linear light depth instead of the
// rasterizer's screen-space interpolation of z_l * w / w.
#ifdef SHADOWFIT_LINEAR_DEPTH
in float fittedLightDepth;
#endif

void main() {
#ifdef SHADOWFIT_LINEAR_DEPTH
  gl_FragDepth = fittedLightDepth;
#endif
}
