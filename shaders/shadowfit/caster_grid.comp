#version 450 core
// fit-counted (thesis §3.2's counting buffer, built with compute atomics): every visible camera
// pixel scatters its light depth into a light-space grid at S' resolution, keeping each cell's
// nearest and farthest (image atomics on the float's bits: light depths are >= 0, where the bits
// order as the values do; the grid is 2N x N, the nearest in its left half). A cell whose samples
// lie further apart in depth than the keep test's tolerance holds a caster over a receiver, the
// thesis' pair; coarse_min.comp spreads those cells' nearest depths to their neighbours, and the
// keep test reads that instead of S'. No light pass; casters the camera does not see are not in
// the grid (docs/design/fit.md, "fit-counted").
layout(local_size_x = 16, local_size_y = 16) in;
#include "shadowfit/light_space.glsl"

layout(binding = SHADOWFIT_INPUT_UNIT) uniform sampler2D shadowfitInput;  // the camera depth
layout(location = SHADOWFIT_LOC_WORLD_FROM_CAMERA_CLIP) uniform mat4 worldFromCameraClip;
layout(location = SHADOWFIT_LOC_LIGHT_CLIP_FROM_WORLD) uniform mat4 lightClipFromWorld;
layout(location = SHADOWFIT_LOC_LIGHT_VIEW_Z_ROW) uniform vec4 lightViewZRow;
layout(r32ui, binding = SHADOWFIT_CONTROL_IMAGE_UNIT) uniform uimage2D shadowfitCasterGrid;

void main() {
  ivec2 size = textureSize(shadowfitInput, 0);
  ivec2 pixel = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(pixel, size))) return;
  float depth = texelFetch(shadowfitInput, pixel, 0).r;
  if (depth >= 1.0) return;  // sky
  vec3 wsPosition;
  ShadowfitBaseLight b = shadowfitBaseLightOfCameraPixel(pixel, size, depth, worldFromCameraClip, lightClipFromWorld,
                                                         lightViewZRow, wsPosition);
  if (!b.inFront || any(isnan(b.coords)) || any(greaterThan(abs(b.coords.xy), vec2(1.0)))) return;
  ivec2 cells = imageSize(shadowfitCasterGrid) / ivec2(2, 1);  // the nearest depths, then the farthest
  ivec2 cell = clamp(ivec2(floor((b.coords.xy * 0.5 + 0.5) * vec2(cells))), ivec2(0), cells - 1);
  uint bits = floatBitsToUint(max(b.coords.z, 0.0));
  imageAtomicMin(shadowfitCasterGrid, cell, bits);
  imageAtomicMax(shadowfitCasterGrid, cell + ivec2(cells.x, 0), bits);
}
