#version 450 core
// Camera pre-pass in control-texture mode (thesis §4.1): each visible pixel's scene-fit light
// coordinates, and in w its view depth where the reduction keeps it, else 0 (shadowfitControlW;
// fit-shadowed asks S' first, §3.2).
#include "shadowfit/light_space.glsl"
#include "shadowfit/keep_pixel.glsl"

#include "common/mesh_varyings.glsl"

layout(location = 0) out vec4 outControl;

void main() {
  ShadowfitBaseLight b = shadowfitBaseLight(mesh.wsPosition);
  outControl = vec4(b.coords, shadowfitControlW(b, shadowfitViewDepth(mesh.wsPosition)));
}
