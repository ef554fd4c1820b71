#include "lamps/lamp_fit_atlas.hpp"

#include <algorithm>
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

LampLayout fitAtlasLayout(std::span<const Light> lamps, std::span<const LampFaceDemand> faces, int side) {
  LampLayout layout;
  layout.side = side;
  layout.layers = 1;
  std::vector<LampSlot> slots;
  std::vector<int> pixels;  // each slot's kept pixels
  for (std::size_t k = 0; k < lamps.size(); ++k) {
    bool seen = false;
    for (int f = 0; f < lampFaceCount(lamps[k]); ++f) {
      const LampFaceDemand& d = faces[6 * k + static_cast<std::size_t>(f)];
      if (d.count == 0) continue;
      seen = true;
      const glm::vec2 extent = glm::max(d.hi - d.lo, glm::vec2(0.0f));
      const glm::vec2 pad = glm::vec2(0.02f * std::max(extent.x, extent.y) + 1e-3f);
      const glm::vec2 lo = glm::max(d.lo - pad, glm::vec2(-1.0f)), hi = glm::min(d.hi + pad, glm::vec2(1.0f));
      const float wanted = d.sideFor(kFitAtlasDemandPercent) * 0.5f * std::max(hi.x - lo.x, hi.y - lo.y);
      const int size = std::clamp(nextPowerOfTwo(wanted), kFitAtlasMinSlot, std::max(side / 2, kFitAtlasMinSlot));
      slots.push_back({static_cast<int>(k), f, 0, 0, 0, size, glm::vec4(lo, hi)});
      pixels.push_back(d.count);
    }
    layout.inView += seen ? 1 : 0;
  }
  // Too much for the atlas: every slot above the minimum halves, round by round.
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
    if (minimum == 1) break;  // more faces than texels: the Z-order walk below stops at the edge
    minimum /= 2;
  }
  // Room left over: every slot doubles while all of them fit (in proportion to their demand), then
  // the faces with the most kept pixels double one by one while one more fits; a texel more per
  // pixel is worth having at equal memory.
  const int largest = std::max(side / 2, kFitAtlasMinSlot);
  auto doubledFits = [&](const LampSlot& s) { return s.size < largest && area() + 3LL * s.size * s.size <= room; };
  while (!slots.empty() && area() * 4 <= room &&
         std::all_of(slots.begin(), slots.end(), [&](const LampSlot& s) { return s.size < largest; }))
    for (LampSlot& s : slots) s.size *= 2;
  std::vector<std::size_t> byPixels(slots.size());
  std::iota(byPixels.begin(), byPixels.end(), std::size_t{0});
  std::stable_sort(byPixels.begin(), byPixels.end(), [&](std::size_t a, std::size_t b) { return pixels[a] > pixels[b]; });
  for (const std::size_t i : byPixels)
    if (doubledFits(slots[i])) slots[i].size *= 2;
  // Largest first along the Z-order curve.
  std::stable_sort(slots.begin(), slots.end(), [](const LampSlot& a, const LampSlot& b) { return a.size > b.size; });
  long long cursor = 0;
  std::size_t placed = 0;
  for (LampSlot& s : slots) {
    const long long cell = static_cast<long long>(s.size) * s.size;
    if (cursor + cell > room) break;
    const unsigned index = static_cast<unsigned>(cursor / cell);
    s.x = compact(index) * s.size;
    s.y = compact(index >> 1) * s.size;
    cursor += cell;
    ++placed;
  }
  slots.resize(placed);
  for (LampSlot& s : slots) {
    // The crop's sides on the face's edge, widened by the seam.
    const glm::vec2 lo(s.crop.x, s.crop.y), hi(s.crop.z, s.crop.w);
    const glm::vec2 seam = kLampSeamTexels * (hi - lo) / static_cast<float>(s.size);
    s.crop = glm::vec4(lo - glm::mix(glm::vec2(0.0f), seam, glm::lessThanEqual(lo, glm::vec2(-1.0f))),
                       hi + glm::mix(glm::vec2(0.0f), seam, glm::greaterThanEqual(hi, glm::vec2(1.0f))));
  }
  // Lamp order, faces in order within each (the slot index per face is what lookups use).
  std::stable_sort(slots.begin(), slots.end(), [](const LampSlot& a, const LampSlot& b) {
    return a.lamp != b.lamp ? a.lamp < b.lamp : a.face < b.face;
  });
  layout.slots = std::move(slots);
  finishFaceSlots(layout, lamps.size());
  return layout;
}

}  // namespace shadowfit
