#include "lamps/lamp_fit_atlas.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

namespace shadowfit {
namespace {

int nextPowerOfTwo(float v) {
  int p = 1;
  while (static_cast<float>(p) < v && p < (1 << 20)) p <<= 1;
  return p;
}

// Every second bit of v, packed (the inverse of the Z-order interleave).
int compact(unsigned v) {
  v &= 0x55555555u;
  v = (v | (v >> 1)) & 0x33333333u;
  v = (v | (v >> 2)) & 0x0F0F0F0Fu;
  v = (v | (v >> 4)) & 0x00FF00FFu;
  v = (v | (v >> 8)) & 0x0000FFFFu;
  return static_cast<int>(v);
}

// The Z-order interleave: v's bits spread to every second bit.
unsigned spread(unsigned v) {
  v &= 0x0000FFFFu;
  v = (v | (v << 8)) & 0x00FF00FFu;
  v = (v | (v << 4)) & 0x0F0F0F0Fu;
  v = (v | (v << 2)) & 0x33333333u;
  v = (v | (v << 1)) & 0x55555555u;
  return v;
}

// Where an aligned square of `size` at (x, y) starts on the Z-order curve, in texels: every
// aligned square is one run of the curve, so two overlap exactly when their runs do.
long long zStart(int x, int y, int size) {
  const unsigned index = spread(static_cast<unsigned>(x / size)) | (spread(static_cast<unsigned>(y / size)) << 1);
  return static_cast<long long>(index) * size * size;
}

}  // namespace

float demandBinSide(int bin) { return std::exp2(4.0f + 0.5f * static_cast<float>(bin + 1)); }

float LampFaceDemand::sideFor(int percent) const {
  if (demanded <= 0) return 0.0f;
  const long long wanted = (static_cast<long long>(demanded) * percent + 99) / 100;
  long long seen = 0;
  for (int b = 0; b < kLampDemandBins; ++b) {
    seen += demand[static_cast<std::size_t>(b)];
    if (seen >= wanted) return demandBinSide(b);
  }
  return demandBinSide(kLampDemandBins - 1);
}

namespace {

// Snapped outward to a grid of a sixteenth of its larger extent (a power of two of the face's
// units), so that a box that moves a little keeps its crop.
glm::vec4 snappedBox(glm::vec2 lo, glm::vec2 hi) {
  const float extent = std::max(std::max(hi.x - lo.x, hi.y - lo.y), 1e-6f);
  int e = 0;
  const float m = std::frexp(extent / 16.0f, &e);  // m 2^e, m in [0.5, 1): exact, as the shader's frexp
  const float step = std::ldexp(1.0f, m > 0.5f ? e : e - 1);
  lo = glm::max(glm::floor(lo / step) * step, glm::vec2(-1.0f));
  hi = glm::min(glm::ceil(hi / step) * step, glm::vec2(1.0f));
  return glm::vec4(lo, hi);
}

// A face's request: its crop (the padded box; holding still, snapped, or last frame's crop while
// that still holds the box and is at most kFitAtlasKeepLooser as large) and the power of two its
// demand asks for there (holding still, last frame's request while the demand stays in its band).
LampSlot askForSlot(int lamp, int face, const LampFaceDemand& d, int side, bool holdStill, const LampSlot* previous) {
  const glm::vec2 extent = glm::max(d.hi - d.lo, glm::vec2(0.0f));
  const glm::vec2 pad = glm::vec2(0.02f * std::max(extent.x, extent.y) + 1e-3f);
  glm::vec4 crop(glm::max(d.lo - pad, glm::vec2(-1.0f)), glm::min(d.hi + pad, glm::vec2(1.0f)));
  if (holdStill) crop = snappedBox(glm::vec2(crop), glm::vec2(crop.z, crop.w));
  if (previous != nullptr) {
    const glm::vec4 p = previous->crop;
    const bool holds = p.x <= crop.x && p.y <= crop.y && p.z >= crop.z && p.w >= crop.w;
    const float was = std::max(p.z - p.x, p.w - p.y), now = std::max(crop.z - crop.x, crop.w - crop.y);
    if (holds && was <= kFitAtlasKeepLooser * now) crop = p;
  }
  const float wanted = d.sideFor(kFitAtlasDemandPercent) * 0.5f * std::max(crop.z - crop.x, crop.w - crop.y);
  int size = nextPowerOfTwo(wanted);
  if (previous != nullptr && previous->requested > 0) {
    const float r = static_cast<float>(previous->requested);
    if (wanted > kFitAtlasKeepBand * 0.5f * r && wanted <= r / kFitAtlasKeepBand) size = previous->requested;
  }
  LampSlot slot;
  slot.lamp = lamp;
  slot.face = face;
  slot.size = slot.requested = std::clamp(size, kFitAtlasMinSlot, std::max(side / 2, kFitAtlasMinSlot));
  slot.crop = crop;
  return slot;
}

int octave(int count) { return static_cast<int>(std::bit_width(static_cast<unsigned>(count))) - 1; }

// The sizes against the room: too much halves every slot above the minimum, round by round; room
// left doubles all while they fit, then one by one those with the most kept pixels (by octave:
// ranks that do not swap with every frame's noise), ties in face order.
void fitToRoom(std::vector<LampSlot>& slots, std::span<const int> pixels, int side) {
  auto area = [&]() {
    long long a = 0;
    for (const LampSlot& s : slots) a += static_cast<long long>(s.size) * s.size;
    return a;
  };
  const long long room = static_cast<long long>(side) * side;
  int minimum = kFitAtlasMinSlot;
  while (area() > room) {
    bool halved = false;
    for (LampSlot& s : slots)
      if (s.size > minimum) {
        s.size /= 2;
        halved = true;
      }
    if (halved) continue;
    if (minimum == 1) break;  // more faces than texels: the Z-order walk stops at the edge
    minimum /= 2;
  }
  const int largest = std::max(side / 2, kFitAtlasMinSlot);
  while (!slots.empty() && area() * 4 <= room &&
         std::all_of(slots.begin(), slots.end(), [&](const LampSlot& s) { return s.size < largest; }))
    for (LampSlot& s : slots) s.size *= 2;
  std::vector<std::size_t> byPixels(slots.size());
  std::iota(byPixels.begin(), byPixels.end(), std::size_t{0});
  std::stable_sort(byPixels.begin(), byPixels.end(), [&](std::size_t a, std::size_t b) { return octave(pixels[a]) > octave(pixels[b]); });
  for (const std::size_t i : byPixels)
    if (slots[i].size < largest && area() + 3LL * slots[i].size * slots[i].size <= room) slots[i].size *= 2;
}

}  // namespace

namespace {

// Largest first along the Z-order curve (face order within a size) around the pinned slots, which
// keep their corners: each goes to the first cell of its size past the cursor that no pinned slot
// overlaps. Past the edge: with pins, false (nothing dropped); without, that slot and every later
// one get size 0. lamp_allocate.comp's placeAround is the same rule.
bool placeAround(std::vector<LampSlot>& slots, const std::vector<bool>& pinned, int side) {
  const long long room = static_cast<long long>(side) * side;
  const bool pins = std::find(pinned.begin(), pinned.end(), true) != pinned.end();
  std::vector<std::size_t> order(slots.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return slots[a].size > slots[b].size; });
  long long cursor = 0;
  bool full = false;
  for (const std::size_t i : order) {
    LampSlot& s = slots[i];
    if (pinned[i]) continue;
    const long long cell = static_cast<long long>(s.size) * s.size;
    for (;;) {
      const long long start = (cursor + cell - 1) / cell * cell;
      if (full || start + cell > room) {
        if (pins) return false;
        full = true;
        s.size = 0;
        break;
      }
      long long jump = 0;
      for (std::size_t j = 0; j < slots.size(); ++j) {
        if (!pinned[j]) continue;
        const long long a = zStart(slots[j].x, slots[j].y, slots[j].size), b = a + static_cast<long long>(slots[j].size) * slots[j].size;
        if (a < start + cell && start < b) jump = std::max(jump, b);
      }
      if (jump > 0) {
        cursor = jump;
        continue;
      }
      const unsigned index = static_cast<unsigned>(start / cell);
      s.x = compact(index) * s.size;
      s.y = compact(index >> 1) * s.size;
      cursor = start + cell;
      break;
    }
  }
  return true;
}

}  // namespace

LampLayout fitAtlasLayout(std::span<const Light> lamps, std::span<const LampFaceDemand> faces, int side, bool holdStill,
                          const LampLayout* previous) {
  LampLayout layout;
  layout.side = side;
  layout.layers = 1;
  const bool continues = holdStill && previous != nullptr && previous->side == side && previous->faceSlots.size() == lamps.size();
  std::vector<LampSlot> slots;
  std::vector<int> pixels;  // each slot's kept pixels
  for (std::size_t k = 0; k < lamps.size(); ++k) {
    bool seen = false;
    for (int f = 0; f < lampFaceCount(lamps[k]); ++f) {
      const LampFaceDemand& d = faces[6 * k + static_cast<std::size_t>(f)];
      if (d.count == 0) continue;
      seen = true;
      const int was = continues ? previous->faceSlots[k][static_cast<std::size_t>(f)] : -1;
      slots.push_back(
          askForSlot(static_cast<int>(k), f, d, side, holdStill, was >= 0 ? &previous->slots[static_cast<std::size_t>(was)] : nullptr));
      pixels.push_back(d.count);
    }
    layout.inView += seen ? 1 : 0;
  }
  fitToRoom(slots, pixels, side);
  // A face that keeps last frame's size keeps its place (its cache can then hit); the others go
  // around them, or, when that leaves one without room, every slot is placed anew.
  std::vector<bool> pinned(slots.size(), false);
  for (std::size_t i = 0; i < slots.size() && continues; ++i) {
    const int was = previous->faceSlots[static_cast<std::size_t>(slots[i].lamp)][static_cast<std::size_t>(slots[i].face)];
    const LampSlot* p = was >= 0 ? &previous->slots[static_cast<std::size_t>(was)] : nullptr;
    if (p != nullptr && p->size == slots[i].size) pinned[i] = true, slots[i].x = p->x, slots[i].y = p->y;
  }
  if (!placeAround(slots, pinned, side)) placeAround(slots, std::vector<bool>(slots.size(), false), side);
  std::erase_if(slots, [](const LampSlot& s) { return s.size == 0; });
  // Lamp order, faces in order within each (the slot index per face is what lookups use).
  std::stable_sort(slots.begin(), slots.end(), [](const LampSlot& a, const LampSlot& b) {
    return a.lamp != b.lamp ? a.lamp < b.lamp : a.face < b.face;
  });
  layout.slots = std::move(slots);
  finishFaceSlots(layout, lamps.size());
  return layout;
}

}  // namespace shadowfit
