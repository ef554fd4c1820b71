// The crop transform T (thesis §3.1, §3.4) from the reduction's bounds. Mirrors
// computeLightCrop() in src/shadow/light_crop.cpp operation for operation.
struct ShadowfitCrop {
  vec3 scale;
  vec3 bias;
  bool fitted;
};

ShadowfitCrop shadowfitComputeCrop(vec3 boundsMin, vec3 boundsMax, uint count, float resolution,
                                   float paddingTexels, bool tightDepth, float minExtent) {
  ShadowfitCrop crop;
  crop.scale = vec3(1.0);
  crop.bias = vec3(0.0);
  crop.fitted = false;
  if (count == 0u) return crop;
  vec2 lo = clamp(boundsMin.xy, vec2(-1.0), vec2(1.0));
  vec2 hi = clamp(boundsMax.xy, vec2(-1.0), vec2(1.0));
  vec2 center = 0.5 * (lo + hi);
  float padding = clamp(paddingTexels, 0.0, 0.25 * resolution);
  vec2 size = max(hi - lo, vec2(minExtent)) * (resolution / (resolution - 2.0 * padding));
  vec2 cropLo = max(center - 0.5 * size, vec2(-1.0));
  vec2 cropHi = min(center + 0.5 * size, vec2(1.0));
  vec2 extent = cropHi - cropLo;
  crop.scale = vec3(2.0 / extent.x, 2.0 / extent.y, 1.0);
  crop.bias = vec3(-(cropHi.x + cropLo.x) / extent.x, -(cropHi.y + cropLo.y) / extent.y, 0.0);
  if (tightDepth) {
    float range = max(boundsMax.z - boundsMin.z, 0.0);
    float margin = 0.01 * range + 1e-4;
    float zLo = boundsMin.z - margin;
    float zHi = boundsMax.z + margin;
    float zExtent = zHi - zLo;
    crop.scale.z = 1.0 / zExtent;
    crop.bias.z = -zLo / zExtent;
  }
  crop.fitted = true;
  return crop;
}

// Depth partitions (SDSM): the far end, in view depth, of partition k of `count` that split the
// view-depth range [lo, hi] logarithmically (each partition's far/near ratio the same). Mirrors
// logPartitionSplit() in src/shadow/partitions.cpp.
float shadowfitPartitionSplit(float lo, float hi, int k, int count) {
  if (k + 1 >= count) return hi;
  float near = max(lo, 1e-6);
  return near * pow(max(hi, near) / near, float(k + 1) / float(count));
}

// Light-space tiles: a grid of `count` cells over the kept pixels' box [lo, hi] (x, y of the scene
// fit), more cells along its longer side: 2 and 3 side by side, 4 as 2 x 2, 8 as 4 x 2 (a count
// the grid cannot fill leaves its last layers unused). The cell of point p, row-major.
ivec2 shadowfitTileGrid(int count, vec2 extent) {
  int rows = count >= 4 ? int(floor(sqrt(float(count)))) : 1;
  int columns = count / rows;
  return extent.x >= extent.y ? ivec2(columns, rows) : ivec2(rows, columns);
}

int shadowfitTileOf(vec2 p, vec2 lo, vec2 hi, int count) {
  ivec2 grid = shadowfitTileGrid(count, hi - lo);
  vec2 t = (p - lo) / max(hi - lo, vec2(1e-12));
  ivec2 cell = clamp(ivec2(floor(t * vec2(grid))), ivec2(0), grid - 1);
  return cell.y * grid.x + cell.x;
}

uint shadowfitOrderedBits(float value) {
  uint bits = floatBitsToUint(value);
  return (bits & 0x80000000u) != 0u ? ~bits : (bits | 0x80000000u);
}

float shadowfitFloatFromOrderedBits(uint bits) {
  return uintBitsToFloat((bits & 0x80000000u) != 0u ? (bits & 0x7FFFFFFFu) : ~bits);
}
