#version 450 core
// fit-atlas's slots on the GPU (src/lamps/lamp_allocation.cpp): the one reduction's figures per
// lamp and face (common/lamp_faces.glsl) become slots of the atlas and their views, written to the
// slot buffer (record 6 k + f, side 0 for none) that the caster draws and the lookups read, with
// nothing read back. The rule is fitAtlasLayout's (src/lamps/lamp_fit_atlas.hpp), step for step,
// and must stay so (the test compares them slot by slot): each face with a kept pixel asks for a
// power of two from its demand; too little room halves all alike; room left doubles all, then the
// faces with the most kept pixels one by one; packed largest first along a Z-order curve.
layout(local_size_x = 256) in;

#define LAMP_SLOTS_ACCESS  // written here
#include "common/lamps.glsl"
#include "common/lamp_faces.glsl"

layout(location = 0) uniform int atlasSide;

#define MAX_FACES 384  // 6 faces of kMaxShadedLamps lamps
#define DEMAND_PERCENT 95u  // kFitAtlasDemandPercent
#define MIN_SLOT 16         // kFitAtlasMinSlot
#define SEAM_TEXELS 1.5     // kLampSeamTexels

shared int slotSize[MAX_FACES];  // 0: no slot
shared uint slotPixels[MAX_FACES];
shared vec4 slotCrop[MAX_FACES];
shared ivec2 slotCorner[MAX_FACES];
shared int byPixels[MAX_FACES];  // the faces with a slot, most kept pixels first (ties: face order)
shared int slotted;

int nextPowerOfTwo(float v) {
  int p = 1;
  while (float(p) < v && p < (1 << 20)) p <<= 1;
  return p;
}

// Every second bit of v, packed (the inverse of the Z-order interleave).
int compact(uint v) {
  v &= 0x55555555u;
  v = (v | (v >> 1)) & 0x33333333u;
  v = (v | (v >> 2)) & 0x0F0F0F0Fu;
  v = (v | (v >> 4)) & 0x00FF00FFu;
  v = (v | (v >> 8)) & 0x0000FFFFu;
  return int(v);
}

// LampFaceDemand::sideFor: the whole face's side that gives DEMAND_PERCENT of the demanded pixels a texel.
float sideFor(int i) {
  uint demanded = faceBounds[i].demanded;
  if (demanded == 0u) return 0.0;
  uint wanted = (demanded * DEMAND_PERCENT + 99u) / 100u;
  uint seen = 0u;
  for (int b = 0; b < LAMP_DEMAND_BINS; ++b) {
    seen += faceBounds[i].demand[b];
    if (seen >= wanted) return exp2(4.0 + 0.5 * float(b + 1));
  }
  return exp2(4.0 + 0.5 * float(LAMP_DEMAND_BINS));
}

void askForSlot(int i) {
  slotSize[i] = 0;
  int k = i / 6, f = i % 6;
  int faces = lamps[k].directionKind.w > 1.5 ? 6 : 1;
  if (f >= faces || faceBounds[i].count == 0u) return;
  vec2 lo = vec2(fromOrderedBits(faceBounds[i].minBits[0]), fromOrderedBits(faceBounds[i].minBits[1]));
  vec2 hi = vec2(fromOrderedBits(faceBounds[i].maxBits[0]), fromOrderedBits(faceBounds[i].maxBits[1]));
  vec2 extent = max(hi - lo, vec2(0.0));
  vec2 pad = vec2(0.02 * max(extent.x, extent.y) + 1e-3);
  lo = max(lo - pad, vec2(-1.0));
  hi = min(hi + pad, vec2(1.0));
  float wanted = sideFor(i) * 0.5 * max(hi.x - lo.x, hi.y - lo.y);
  slotSize[i] = clamp(nextPowerOfTwo(wanted), MIN_SLOT, max(atlasSide / 2, MIN_SLOT));
  slotPixels[i] = faceBounds[i].count;
  slotCrop[i] = vec4(lo, hi);
}

// Thread 0: the sizes against the room, then the places (doubles: the areas are exact integers).
void fitAndPlace(int faces) {
  double room = double(atlasSide) * double(atlasSide);
  double area = 0.0;
  for (int i = 0; i < faces; ++i) area += double(slotSize[i]) * double(slotSize[i]);
  int minimum = MIN_SLOT;
  while (area > room) {
    bool halved = false;
    for (int i = 0; i < faces; ++i)
      if (slotSize[i] > minimum) {
        area -= 0.75 * double(slotSize[i]) * double(slotSize[i]);
        slotSize[i] /= 2;
        halved = true;
      }
    if (halved) continue;
    if (minimum == 1) break;
    minimum /= 2;
  }
  int largest = max(atlasSide / 2, MIN_SLOT);
  bool allBelow = slotted > 0;
  for (int i = 0; i < faces; ++i) allBelow = allBelow && (slotSize[i] == 0 || slotSize[i] < largest);
  while (allBelow && area * 4.0 <= room) {
    area *= 4.0;
    for (int i = 0; i < faces; ++i) {
      slotSize[i] *= 2;
      allBelow = allBelow && (slotSize[i] == 0 || slotSize[i] < largest);
    }
  }
  for (int r = 0; r < slotted; ++r) {
    int i = byPixels[r];
    double cell = double(slotSize[i]) * double(slotSize[i]);
    if (slotSize[i] < largest && area + 3.0 * cell <= room) {
      slotSize[i] *= 2;
      area += 3.0 * cell;
    }
  }
  // Largest first (face order within a size) along the Z-order curve; past the edge, no slot.
  double cursor = 0.0;
  bool full = false;
  for (int size = largest; size >= 1; size /= 2)
    for (int i = 0; i < faces; ++i) {
      if (slotSize[i] != size) continue;
      double cell = double(size) * double(size);
      if (full || cursor + cell > room) {
        full = true;
        slotSize[i] = 0;
        continue;
      }
      uint index = uint(cursor / cell);
      slotCorner[i] = ivec2(compact(index), compact(index >> 1)) * size;
      cursor += cell;
    }
}

// The slot's record: the crop T of the face's whole view (thesis §3.1), its sides on the face's
// edge widened by SEAM_TEXELS so that a cube's lookups near the edge find their footprint.
void writeSlot(int i) {
  int size = slotSize[i];
  if (size == 0) {
    lampSlots[i].params = vec4(0.0);
    lampSlots[i].rect = vec4(0.0);
    return;
  }
  vec2 lo = slotCrop[i].xy, hi = slotCrop[i].zw;
  vec2 seam = SEAM_TEXELS * (hi - lo) / float(size);
  lo -= mix(vec2(0.0), seam, lessThanEqual(lo, vec2(-1.0)));
  hi += mix(vec2(0.0), seam, greaterThanEqual(hi, vec2(1.0)));
  vec2 scale = 2.0 / max(hi - lo, vec2(1e-6)), offset = -(hi + lo) / max(hi - lo, vec2(1e-6));
  mat4 crop = mat4(1.0);
  crop[0][0] = scale.x;
  crop[1][1] = scale.y;
  crop[3][0] = offset.x;
  crop[3][1] = offset.y;
  float side = float(atlasSide);
  lampSlots[i].clipFromWorld = crop * lampFaceViews[i];
  lampSlots[i].rect = vec4(vec2(slotCorner[i]) / side, vec2(float(size) / side));
  lampSlots[i].params = vec4(0.0, lamps[i / 6].cosines.z * max(hi.x - lo.x, hi.y - lo.y) / float(size), float(size), 0.0);
  lampSlots[i].crop = vec4(lo, hi);
}

void main() {
  int faces = min(6 * lampCount.x, MAX_FACES);
  int local = int(gl_LocalInvocationIndex);
  if (local == 0) slotted = 0;
  for (int i = local; i < faces; i += 256) askForSlot(i);
  barrier();
  // Each face's rank by kept pixels (stable: ties keep face order).
  for (int i = local; i < faces; i += 256) {
    if (slotSize[i] == 0) continue;
    int rank = 0;
    for (int j = 0; j < faces; ++j)
      if (slotSize[j] > 0 && (slotPixels[j] > slotPixels[i] || (slotPixels[j] == slotPixels[i] && j < i))) ++rank;
    byPixels[rank] = i;
    atomicAdd(slotted, 1);
  }
  barrier();
  if (local == 0) fitAndPlace(faces);
  barrier();
  for (int i = local; i < faces; i += 256) writeSlot(i);
}
