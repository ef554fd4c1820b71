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
// measured worse mismatch on the default path; README "Shadow-map sets". Scores of texel size
// over view depth, worst box or summed over pixels, preferred the tiles in close-ups where they
// measure worse.)
layout(local_size_x = 8) in;
#define SHADOWFIT_LIGHT_WRITABLE
#include "shadowfit/light_space.glsl"
#include "shadowfit/light_crop.glsl"
#include "shadowfit/bounds_buffer.glsl"

// x: fitted map resolution, y: padding in texels, z: 1 for tight depth, w: minimum extent.
layout(location = 0) uniform vec4 cropSettings;
// 0: depth partitions, 1: light-space tiles, 2: adaptive.
layout(location = 1) uniform int partitionLayout;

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

// How many times over the depth partitions' crops cover the kept box's crop.
float depthCoverage(int count) {
  float covered = 0.0;
  vec4 lo, hi;
  for (int i = 0; i < count; ++i) {
    if (bounds.layers[i].count == 0u) continue;
    ShadowfitCrop c = cropOf(bounds.layers[i], lo, hi);
    covered += 4.0 / (c.scale.x * c.scale.y);
  }
  ShadowfitCrop whole = cropOf(bounds.kept, lo, hi);
  return covered / (4.0 / (whole.scale.x * whole.scale.y));
}

void main() {
  int k = int(gl_GlobalInvocationID.x);
  int count = shadowfitLayerCount();
  if (k >= count) return;
  bool tiles = false;
  float coverage = 0.0;
  if (count > 1 && partitionLayout != 0) {
    coverage = depthCoverage(count);
    tiles = partitionLayout == 1 || coverage > kTilesAboveCoverage;
  }
  ShadowfitBox box = tiles ? bounds.tiles[k] : bounds.layers[k];
  uint anyKept = 0u;
  for (int i = 0; i < count; ++i) anyKept += bounds.layers[i].count;
  vec4 lo, hi;
  ShadowfitCrop crop = cropOf(box, lo, hi);
  bool used = box.count > 0u || (k == 0 && anyKept == 0u);
  shadowfitLight.cropScale[k] = used ? vec4(crop.scale, 1.0) : vec4(0.0, 0.0, 1.0, 0.0);
  shadowfitLight.cropBias[k] = used ? vec4(crop.bias, crop.fitted ? 1.0 : 0.0) : vec4(2.0, 2.0, 0.0, 0.0);
  float split = 0.0;
  if (count > 1 && bounds.kept.count > 0u) {
    float rangeLo = shadowfitFloatFromOrderedBits(bounds.kept.minBits[3]);
    float rangeHi = shadowfitFloatFromOrderedBits(bounds.kept.maxBits[3]);
    if (!tiles) split = shadowfitPartitionSplit(rangeLo, rangeHi, k, count);
    if (k == 0) shadowfitLight.layoutParams = vec4(tiles ? 1.0 : 0.0, coverage, 0.0, 0.0);
  }
  shadowfitLight.boundsMin[k] = vec4(lo.xyz, float(box.count));
  shadowfitLight.boundsMax[k] = vec4(hi.xyz, split);
}
