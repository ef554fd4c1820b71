// fit-atlas (GL-free): the thesis' fit carried to many lamps. From the one reduction's figures per
// lamp and cube face (lamp_reduction.hpp: the box of the visible pixels it reaches in the face's
// whole view, their count, a histogram of their demand), each face that sees a kept pixel gets a
// slot cropped to its box (T, thesis §3.1) and sized by its demand, packed into one atlas.
#pragma once

#include "lamps/lamp_layout.hpp"

#include <array>
#include <span>

namespace shadowfit {

// Demand bins: the slot side (for the whole face) at which a pixel's footprint is one texel, on
// a log scale from 2^4 in half octaves (mirrors LAMP_DEMAND_BINS in shaders/shadowfit/lamp_reduce.comp).
inline constexpr int kLampDemandBins = 24;
float demandBinSide(int bin);  // the bin's upper edge: 2^(4 + (bin + 1) / 2)

struct LampFaceDemand {
  glm::vec2 lo{1.0f}, hi{-1.0f};  // the kept pixels' box, in the face's whole view (lampFaceView)
  int count = 0;                  // kept pixels
  int demanded = 0;               // of them, those whose neighbours gave a footprint
  std::array<int, kLampDemandBins> demand{};
  // The whole face's side that gives `percent` of the demanded pixels (rounded up) a texel or
  // more (the upper edge of the bin where that share is reached); 0 without demanded pixels.
  // Integer counts, so that shaders/shadowfit/lamp_allocate.comp decides alike.
  float sideFor(int percent) const;
};

// The share of a face's demanded pixels whose demand the slot meets (before the atlas runs out).
inline constexpr int kFitAtlasDemandPercent = 95;
inline constexpr int kFitAtlasMinSlot = 16;
// Holding still (+cache): a face's box snaps outward to a grid of a sixteenth of its larger extent
// (a power of two of the face's units), and a face keeps last frame's crop while it holds the new
// box and is at most kFitAtlasKeepLooser as large (its larger side), and last frame's request R
// while the demand stays in (kFitAtlasKeepBand R / 2, R / kFitAtlasKeepBand], so that slots keep
// their view and place and the cache hits.
inline constexpr float kFitAtlasKeepLooser = 1.5f;
inline constexpr float kFitAtlasKeepBand = 0.8f;
// `faces`: 6 per lamp (a spot's face 0). A face's slot: its box padded by 2% (and at least a
// thousandth of the face), clamped to the face (held still: above); its request the next power
// of two of sideFor(kFitAtlasDemandPercent) x the crop's larger extent / 2 (held still: above),
// in kFitAtlasMinSlot..side/2. When the slots' area passes the atlas', every slot larger than the
// minimum halves, round by round, so all give up resolution in proportion and none is dropped
// while room is left; when room is left over, every slot doubles while all fit, then the faces
// with the most kept pixels (by octave) double one at a time. Packed largest first along a
// Z-order curve (power-of-two squares in decreasing size never overlap there), face order within
// a size: the same requests give the same places. `previous`: last frame's layout of the same
// lamps and side (the hysteresis), or null. shaders/shadowfit/lamp_allocate.comp is this rule on the GPU,
// step for step.
LampLayout fitAtlasLayout(std::span<const Light> lamps, std::span<const LampFaceDemand> faces, int side, bool holdStill = false,
                          const LampLayout* previous = nullptr);

}  // namespace shadowfit
