#version 450 core
// One invocation per layer: the reduction's boxes to the layer's crop T in the light buffer
// (thesis §3.1, §3.4). A layer with no kept pixel is switched off, its crop set to throw every
// caster outside the map; when no layer has any, layer 0 falls back to the scene fit (the
// identity crop), as the single map always has.
// A set of K > 1 layers has two layouts to choose from (partitionLayout): depth partitions or,
// reduced with SHADOWFIT_LIGHT_TILES, light-space tiles; `adaptive` takes the tiles when the depth
// partitions' rectangles together cover more than the kept box: they then overlap (each slice of
// view depth a long band across the light's view) and spend texels twice, while the tiles cover
// the box once. (A margin for the depth partitions' perspective gain, 1.25 or 2 instead of 1,
// measured worse mismatch on the default path; docs/design/sets.md. Scores of texel size
// over view depth, worst box or summed over pixels, preferred the tiles in close-ups where they
// measure worse.)
// A point light's K layers a face do all of this within the face: layer f * K + i is face f's
// partition (or tile) i, from the face's own kept box.
#define SHADOWFIT_LIGHT_WRITABLE
#include "shadowfit/light_space.glsl"
#include "shadowfit/light_crop.glsl"
#include "shadowfit/bounds_buffer.glsl"
layout(local_size_x = SHADOWFIT_MAX_LAYERS) in;

// x: fitted map resolution, y: padding in texels, z: 1 for tight depth, w: minimum extent.
layout(location = SHADOWFIT_LOC_CROP_SETTINGS) uniform vec4 cropSettings;
// SHADOWFIT_LAYOUT_DEPTH, _LIGHT_TILES or _ADAPTIVE.
layout(location = SHADOWFIT_LOC_PARTITION_LAYOUT) uniform int partitionLayout;
// 1: Stabilize::Snap.
layout(location = SHADOWFIT_LOC_STABILIZE) uniform int stabilize;

ShadowfitCrop cropOf(ShadowfitBox box, out vec4 lo, out vec4 hi) {
  lo = vec4(0.0);
  hi = vec4(0.0);
  if (box.count > 0u) {
    for (int c = 0; c < 4; ++c) {
      lo[c] = shadowfitFloatFromOrderedBits(box.minBits[c]);
      hi[c] = shadowfitFloatFromOrderedBits(box.maxBits[c]);
    }
  }
  return shadowfitComputeCrop(lo.xyz, hi.xyz, box.count, cropSettings.x, cropSettings.y, cropSettings.z > 0.5,
                              cropSettings.w);
}

const float kTilesAboveCoverage = 1.0;

// How many times over the depth partitions' crops of face `face` (layers first .. first + count)
// cover the face's kept box's crop.
float depthCoverage(int face, int first, int count) {
  float covered = 0.0;
  vec4 lo, hi;
  for (int i = first; i < first + count; ++i) {
    if (bounds.layers[i].count == 0u) continue;
    ShadowfitCrop c = cropOf(bounds.layers[i], lo, hi);
    covered += 4.0 / (c.scale.x * c.scale.y);
  }
  ShadowfitCrop whole = cropOf(bounds.kept[face], lo, hi);
  return covered / (4.0 / (whole.scale.x * whole.scale.y));
}

// Stabilize::Snap (include/shadowfit/light_fit_settings.hpp). The grid lives in a frame that does not
// follow the scene fit: for the sun the light's view without its translation, in world units
// (the scene fit's origin and extent move with the scene's bounds), for the spot the projection's
// NDC (fixed by the light). There base NDC n = A u + B per axis. Texel sizes are 2^(step / 16):
// 8 steps per octave measured 8% (path) and 13% (walker view) more mismatch than free crops for
// fit-shadowed, 16 steps 3% and 5% for about as few flips (docs/results/tables.md, "Shimmering").
const float kStepsPerOctave = float(SHADOWFIT_SNAP_STEPS_PER_OCTAVE);

// One axis: the crop's scale and bias (fitted = scale * n + bias) moved onto the grid; `step` is
// last frame's ladder step on entry (with `hasStep`), this frame's on return.
void snapAxis(inout float scale, inout float bias, float A, float B, float resolution, bool hasStep, inout float step) {
  float extent = 2.0 / (scale * A);     // the crop's width in the grid's frame
  float center = (-bias / scale - B) / A;
  // Two texels to spare: the corner moves by up to one when it snaps.
  float needed = ceil(kStepsPerOctave * log2(extent / (resolution - 2.0)));
  // Coarser at once; finer only when two steps finer fit (no toggling on a boundary).
  step = hasStep && step >= needed && step <= needed + 1.0 ? step : needed;
  float texel = exp2(step / kStepsPerOctave);
  float corner = (floor(center / texel) - 0.5 * resolution) * texel;
  scale = 2.0 / (A * resolution * texel);
  bias = -2.0 / (resolution * texel) * (B / A + corner) - 1.0;
  // No coarser than the scene fit itself: then this axis is the scene fit's (as basic's).
  if (scale <= 1.0) {
    scale = 1.0;
    bias = 0.0;
  }
}

void snapCrop(inout ShadowfitCrop crop, int k) {
  float resolution = cropSettings.x;
  bool perspective = shadowfitPerspective();
  mat4 P = shadowfitLight.lightClipFromView, V = shadowfitLight.lightViewFromWorld;
  vec2 A = perspective ? vec2(1.0) : vec2(P[0][0], P[1][1]);
  vec2 B = perspective ? vec2(0.0) : vec2(P[0][0] * V[3][0] + P[3][0], P[1][1] * V[3][1] + P[3][1]);
  bool hasStep = shadowfitLight.snap[k].isSet != 0u;
  vec2 step = shadowfitLight.snap[k].steps;
  snapAxis(crop.scale.x, crop.bias.x, A.x, B.x, resolution, hasStep, step.x);
  snapAxis(crop.scale.y, crop.bias.y, A.y, B.y, resolution, hasStep, step.y);
  shadowfitLight.snap[k] = ShadowfitSnap(step, 1u, 0u);
}

void main() {
  int k = int(gl_GlobalInvocationID.x);
  int count = shadowfitLayerCount();
  if (k >= count) return;
  int perFace = shadowfitLayersPerFace();
  int face = shadowfitFaceOfLayer(k), first = face * perFace, i = k - first;
  bool tiles = false;
  float coverage = 0.0;
  if (perFace > 1 && partitionLayout != SHADOWFIT_LAYOUT_DEPTH) {
    coverage = depthCoverage(face, first, perFace);
    tiles = partitionLayout == SHADOWFIT_LAYOUT_LIGHT_TILES || coverage > kTilesAboveCoverage;
  }
  ShadowfitBox box = tiles ? bounds.tiles[k] : bounds.layers[k];
  uint anyKept = 0u;
  for (int i = 0; i < count; ++i) anyKept += bounds.layers[i].count;
  if (k == 0) {  // the kept pixels (each in one layer, or with K > 1 in its face's range box) over the visible ones
    uint kept = anyKept;
    if (perFace > 1) {
      kept = 0u;
      for (int f = 0; f < count / perFace; ++f) kept += bounds.kept[f].count;
    }
    shadowfitLight.keepShare = bounds.kept[0].seen > 0u ? float(kept) / float(bounds.kept[0].seen) : -1.0;
  }
  vec4 lo, hi;
  ShadowfitCrop crop = cropOf(box, lo, hi);
  bool used = box.count > 0u || (k == 0 && anyKept == 0u);
  // A warped map follows the camera: no grid in it holds still, so its crops are free.
  if (stabilize == 1 && crop.fitted && !shadowfitWarped()) snapCrop(crop, k);
  else shadowfitLight.snap[k] = ShadowfitSnap(vec2(0.0), 0u, 0u);
  // A layer off: a crop that throws every caster outside the map.
  shadowfitLight.layers[k].cropScale = used ? crop.scale : vec3(0.0, 0.0, 1.0);
  shadowfitLight.layers[k].cropBias = used ? crop.bias : vec3(2.0, 2.0, 0.0);
  shadowfitLight.layers[k].flags = used ? SHADOWFIT_LAYER_USED | (crop.fitted ? SHADOWFIT_LAYER_FITTED : 0u) : 0u;
  float split = 0.0;
  if (perFace > 1 && bounds.kept[face].count > 0u) {
    float rangeLo = shadowfitFloatFromOrderedBits(bounds.kept[face].minBits[3]);
    float rangeHi = shadowfitFloatFromOrderedBits(bounds.kept[face].maxBits[3]);
    if (!tiles) split = shadowfitPartitionSplit(rangeLo, rangeHi, i, perFace);
    // The CPU's upload cleared the tiles flag (set when any face takes tiles); the others only
    // read the flags' other bits. The coverage is face 0's.
    if (k == 0) shadowfitLight.depthCoverage = coverage;
    if (i == 0 && tiles) atomicOr(shadowfitLight.flags, SHADOWFIT_FLAG_LIGHT_TILES);
  }
  shadowfitLight.layers[k].boundsMin = lo.xyz;
  shadowfitLight.layers[k].keptPixels = float(box.count);
  shadowfitLight.layers[k].boundsMax = hi.xyz;
  shadowfitLight.layers[k].farSplit = split;
}
