// An alpha-tested (cut-out) surface: the same test in every pass that draws it. The engine's
// caster passes discard the cut-out (light passes through a leaf's holes) and so must its camera
// depth pre-pass, the depth fit() reduces: a hole drawn there hides the receivers seen through it
// from the fit, and their shadows fall outside the crop. The alpha is read at level 0, bilinear,
// whatever the pass's footprint: a mip level picked by the light's view and another by the
// camera's would shape two different surfaces (and a cutoff of 1 would cut every texel that a
// minified level blurs). shadowfit compare's ray-traced truth reads it the same way.
#ifndef SHADOWFIT_ALPHA_CUTOUT_GLSL
#define SHADOWFIT_ALPHA_CUTOUT_GLSL
// Whether the surface is cut out at `texcoord`: factorAlpha times the texture's alpha below
// `cutoff` (glTF MASK: alphaCutoff; 0 for an opaque surface, never cut). The sampler should be
// GL_LINEAR for magnification (level 0 reads through it) with the material's wrap.
bool shadowfitCutOut(sampler2D baseColor, vec2 texcoord, float factorAlpha, float cutoff) {
  return cutoff > 0.0 && factorAlpha * textureLod(baseColor, texcoord, 0.0).a < cutoff;
}
#endif
