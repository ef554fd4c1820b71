#version 450 core
// Camera pre-pass in control-texture mode (thesis §4.1): each visible pixel's scene-fit light
// coordinates, and in w its view depth where the reduction keeps it, else 0 (shadowfitControlW;
// fit-shadowed asks S' first, §3.2, against the receiver's plane: the triangle's own, from the
// screen derivatives of its position, which stay on the triangle at silhouettes).
#include "shadowfit/light_space.glsl"
#include "shadowfit/keep_pixel.glsl"

#include "common/mesh_varyings.glsl"
#include "common/alpha_cutout.glsl"

layout(location = 0) out vec4 outControl;

void main() {
  vec3 wsDx = dFdx(mesh.wsPosition), wsDy = dFdy(mesh.wsPosition);  // before the cut-out's discard
  if (alphaCutOut(mesh.texcoord)) discard;
  ShadowfitBaseLight b = shadowfitBaseLight(mesh.wsPosition);
  vec3 plane = vec3(0.0);
#ifdef SHADOWFIT_FIT_SHADOWED
  plane = shadowfitKeepPlane(mesh.wsPosition, wsDx, wsDy, 0.0, b);
#endif
  outControl = vec4(b.coords, shadowfitControlW(b, plane, shadowfitViewDepth(mesh.wsPosition)));
}
