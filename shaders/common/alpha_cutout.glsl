// A draw's material as SceneGpu binds it before every draw (src/render/scene_gpu.cpp): the base
// colour factor and texture, and the alpha below which MASK and BLEND surfaces are cut out
// (Material::cutoutBelow: the cutoff, one half for BLEND, 0 for opaque). Every mesh fragment
// shader discards the cut-out: the shadow passes (so a leaf's hole lets light through, as the
// truth's rays pass it: src/reference/cutout_mask.hpp), the pre-pass, shading and the metrics.
layout(location = 10) uniform vec4 baseColorFactor;
layout(location = 11) uniform float alphaCutoff;
layout(binding = 7) uniform sampler2D baseColorTexture;  // sRGB colour, linear alpha; 1x1 white without a texture

#include "shadowfit/alpha_cutout.glsl"

// The library's test (level 0, bilinear, as the truth reads it: src/reference/cutout_mask.hpp).
bool alphaCutOut(vec2 texcoord) { return shadowfitCutOut(baseColorTexture, texcoord, baseColorFactor.a, alphaCutoff); }
