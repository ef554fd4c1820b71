#version 450 core
// fit-atlas's slots on the GPU (src/lamps/lamp_allocation.cpp): the one reduction's figures per
// lamp and face (shadowfit/lamp_faces.glsl) become slots of the atlas and their views, written to the
// slot buffer (record 6 k + f, side 0 for none) that the caster draws and the lookups read, with
// nothing read back. The rule is fitAtlasLayout's (src/lamps/lamp_fit_atlas.hpp), step for step,
// and must stay so (the test compares them slot by slot): each face with a kept pixel asks for a
// power of two from its demand in its box; too little room halves all alike; room left doubles
// all, then the faces with the most kept pixels one by one; packed largest first along a Z-order
// curve. Held still (+still, +cache) the boxes snap, and last frame's record of each face, still in the buffer
// until this overwrites it, gives the hysteresis (its crop and request kept while they hold) and
// the test of whether the slot's static depth can come from the cache (same view, same place).
layout(local_size_x = 256) in;

#define LAMP_SLOTS_ACCESS  // written here
#include "shadowfit/lamps.glsl"
#include "shadowfit/lamp_faces.glsl"

layout(location = SHADOWFIT_LOC_LAMP_ATLAS_SIDE) uniform int atlasSide;
layout(location = SHADOWFIT_LOC_LAMP_CACHE_ON) uniform int cacheOn;    // +cache: mark the slots whose static depth is last frame's
layout(location = SHADOWFIT_LOC_LAMP_HOLD_STILL) uniform int holdStill;  // +still (and +cache): snap, hysteresis
// What bench's hit rate counts (since construction): slots written, and of them those from the cache.
layout(std430, binding = SHADOWFIT_LAMP_COUNTERS_BINDING) buffer LampCacheCounters { uint slotsFilled; uint cacheHits; };

#define MAX_FACES 384  // 6 faces of kMaxShadedLamps lamps
#define DEMAND_PERCENT 95u  // kFitAtlasDemandPercent
#define MIN_SLOT 16         // kFitAtlasMinSlot
#define KEEP_LOOSER 1.5     // kFitAtlasKeepLooser
#define KEEP_BAND 0.8       // kFitAtlasKeepBand
#define SEAM_TEXELS 1.5     // kLampSeamTexels

shared int slotSize[MAX_FACES];  // 0: no slot
shared int slotOctave[MAX_FACES];  // of the kept pixels
shared int slotRequested[MAX_FACES];  // before the atlas' room
shared vec4 slotCrop[MAX_FACES];
shared ivec2 slotCorner[MAX_FACES];
shared int byPixels[MAX_FACES];  // the faces with a slot, most kept pixels (by octave) first, ties in face order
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

// The Z-order interleave: v's bits spread to every second bit.
uint spread(uint v) {
  v &= 0x0000FFFFu;
  v = (v | (v << 8)) & 0x00FF00FFu;
  v = (v | (v << 4)) & 0x0F0F0F0Fu;
  v = (v | (v << 2)) & 0x33333333u;
  v = (v | (v << 1)) & 0x55555555u;
  return v;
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

// snappedBox of lamp_fit_atlas.cpp: outward to a grid of a sixteenth of the larger extent.
vec4 snappedBox(vec2 lo, vec2 hi) {
  float extent = max(max(hi.x - lo.x, hi.y - lo.y), 1e-6);
  int e;
  float m = frexp(extent / 16.0, e);  // extent / 16 = m 2^e, m in [0.5, 1): the step 2^e, or 2^(e-1) at m = 0.5
  float step = ldexp(1.0, m > 0.5 ? e : e - 1);
  return vec4(max(floor(lo / step) * step, vec2(-1.0)), min(ceil(hi / step) * step, vec2(1.0)));
}

// askForSlot of lamp_fit_atlas.cpp; last frame's record of the face is still in the buffer.
void askForSlot(int i) {
  slotSize[i] = 0;
  int k = i / 6, f = i % 6;
  int faces = lamps[k].directionKind.w > 1.5 ? 6 : 1;
  if (f >= faces || faceBounds[i].count == 0u) return;
  vec2 lo = vec2(shadowfitFloatFromOrderedBits(faceBounds[i].minBits[0]), shadowfitFloatFromOrderedBits(faceBounds[i].minBits[1]));
  vec2 hi = vec2(shadowfitFloatFromOrderedBits(faceBounds[i].maxBits[0]), shadowfitFloatFromOrderedBits(faceBounds[i].maxBits[1]));
  vec2 extent = max(hi - lo, vec2(0.0));
  vec2 pad = vec2(0.02 * max(extent.x, extent.y) + 1e-3);
  vec4 crop = vec4(max(lo - pad, vec2(-1.0)), min(hi + pad, vec2(1.0)));
  if (holdStill != 0) crop = snappedBox(crop.xy, crop.zw);
  bool had = holdStill != 0 && lampSlots[i].params.z > 0.0;
  if (had) {
    vec4 p = lampSlots[i].crop;
    bool holds = p.x <= crop.x && p.y <= crop.y && p.z >= crop.z && p.w >= crop.w;
    float was = max(p.z - p.x, p.w - p.y), now = max(crop.z - crop.x, crop.w - crop.y);
    if (holds && was <= float(KEEP_LOOSER) * now) crop = p;
  }
  float wanted = sideFor(i) * 0.5 * max(crop.z - crop.x, crop.w - crop.y);
  int size = nextPowerOfTwo(wanted);
  float r = lampSlots[i].state.x;
  if (had && r > 0.0 && wanted > float(KEEP_BAND) * 0.5 * r && wanted <= r / float(KEEP_BAND)) size = int(r);
  slotSize[i] = slotRequested[i] = clamp(size, MIN_SLOT, max(atlasSide / 2, MIN_SLOT));
  slotOctave[i] = findMSB(faceBounds[i].count);
  slotCrop[i] = crop;
}

// Holding still, a face keeps last frame's corner when it keeps last frame's size (its record is
// still in the buffer).
bool pinnedFace(int i, bool pin) { return pin && slotSize[i] > 0 && lampSlots[i].params.z == float(slotSize[i]); }

// placeAround of lamp_fit_atlas.cpp: largest first along the Z-order curve (face order within a
// size) around the pinned slots, each at the first cell of its size past the cursor that no pinned
// slot's run of the curve overlaps. Past the edge: with pins, false (nothing dropped); without,
// that slot and every later one get no slot.
bool placeAround(int faces, int largest, double room, bool pin) {
  for (int i = 0; i < faces; ++i)
    if (pinnedFace(i, pin)) slotCorner[i] = ivec2(lampSlots[i].rect.xy * float(atlasSide) + 0.5);
  double cursor = 0.0;
  bool full = false;
  for (int size = largest; size >= 1; size /= 2)
    for (int i = 0; i < faces; ++i) {
      if (slotSize[i] != size || pinnedFace(i, pin)) continue;
      double cell = double(size) * double(size);
      for (;;) {
        double start = ceil(cursor / cell) * cell;
        if (full || start + cell > room) {
          if (pin) return false;
          full = true;
          slotSize[i] = 0;
          break;
        }
        double jump = 0.0;
        for (int j = 0; j < faces; ++j) {
          if (!pinnedFace(j, pin)) continue;
          double s2 = double(slotSize[j]) * double(slotSize[j]);
          uvec2 at = uvec2(slotCorner[j] / slotSize[j]);
          double a = double(spread(at.x) | (spread(at.y) << 1)) * s2;
          if (a < start + cell && start < a + s2) jump = max(jump, a + s2);
        }
        if (jump > 0.0) {
          cursor = jump;
          continue;
        }
        uint index = uint(start / cell);
        slotCorner[i] = ivec2(compact(index), compact(index >> 1)) * size;
        cursor = start + cell;
        break;
      }
    }
  return true;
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
  // A face that keeps last frame's size keeps its place; the others go around them, or, when that
  // leaves one without room, every slot is placed anew (fitAtlasLayout's rule).
  if (!placeAround(faces, largest, room, holdStill != 0)) placeAround(faces, largest, room, false);
}

// The slot's record: the crop T of the face's whole view (thesis §3.1), its sides on the face's
// edge widened by SEAM_TEXELS (lampSlotView), and whether its static depth is last frame's.
void writeSlot(int i) {
  int size = slotSize[i];
  if (size == 0) {
    lampSlots[i].params = vec4(0.0);
    lampSlots[i].rect = vec4(0.0);
    lampSlots[i].state = vec4(0.0);
    return;
  }
  vec2 lo = slotCrop[i].xy, hi = slotCrop[i].zw;
  vec2 seam = SEAM_TEXELS * (hi - lo) / float(max(size, 8));
  lo -= mix(vec2(0.0), seam, lessThanEqual(lo, vec2(-1.0)));
  hi += mix(vec2(0.0), seam, greaterThanEqual(hi, vec2(1.0)));
  vec2 extent = max(hi - lo, vec2(1e-6));
  vec2 scale = 2.0 / extent, offset = -(hi + lo) / extent;
  mat4 crop = mat4(1.0);
  crop[0][0] = scale.x;
  crop[1][1] = scale.y;
  crop[3][0] = offset.x;
  crop[3][1] = offset.y;
  float side = float(atlasSide);
  mat4 view = crop * lampFaceViews[i];
  vec4 rect = vec4(vec2(slotCorner[i]) / side, vec2(float(size) / side));
  bool hit = cacheOn != 0 && lampSlots[i].params.z == float(size) && lampSlots[i].rect == rect &&
             lampSlots[i].crop == slotCrop[i] && lampSlots[i].clipFromWorld == view;
  lampSlots[i].clipFromWorld = view;
  lampSlots[i].rect = rect;
  lampSlots[i].params = vec4(0.0, lamps[i / 6].cosines.z * max(hi.x - lo.x, hi.y - lo.y) / float(size), float(size), 0.0);
  lampSlots[i].crop = slotCrop[i];
  lampSlots[i].state = vec4(float(slotRequested[i]), hit ? 1.0 : 0.0, 0.0, 0.0);
  atomicAdd(slotsFilled, 1u);
  if (hit) atomicAdd(cacheHits, 1u);
}

void main() {
  int faces = min(6 * lampCount.x, MAX_FACES);
  int local = int(gl_LocalInvocationIndex);
  if (local == 0) slotted = 0;
  for (int i = local; i < faces; i += 256) askForSlot(i);
  barrier();
  // Each face's rank by kept pixels, by octave (ties keep face order).
  for (int i = local; i < faces; i += 256) {
    if (slotSize[i] == 0) continue;
    int rank = 0;
    for (int j = 0; j < faces; ++j)
      if (slotSize[j] > 0 && (slotOctave[j] > slotOctave[i] || (slotOctave[j] == slotOctave[i] && j < i))) ++rank;
    byPixels[rank] = i;
    atomicAdd(slotted, 1);
  }
  barrier();
  if (local == 0) fitAndPlace(faces);
  barrier();
  for (int i = local; i < faces; i += 256) writeSlot(i);
}
