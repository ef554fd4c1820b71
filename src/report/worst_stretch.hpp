// The stretch of consecutive frames the report animates: of every window of `length` frames, the
// one whose frames flipped the most receivers (summed over the techniques), then the one with the
// most errors; shorter runs are one window. Holds each frame's images (one per technique) for the
// current window and the best so far. GL-free.
#pragma once

#include "util/image.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>
#include <vector>

namespace shadowfit {

struct StretchFrame {
  std::size_t index = 0;       // the frame's number in the run
  std::int64_t flips = 0;      // receivers whose shadow test flipped since the frame before
  std::int64_t errors = 0;     // receivers where it disagrees with truth
  std::vector<Image> images;   // one per technique
};

class WorstStretch {
 public:
  explicit WorstStretch(std::size_t length) : length_(length < 1 ? 1 : length) {}

  void add(StretchFrame frame) {
    window_.push_back(std::move(frame));
    if (window_.size() > length_) window_.pop_front();
    const Score score = scoreOf(window_);
    // A longer window (the run's start) replaces a shorter one; then the higher score wins.
    if (window_.size() > best_.size() || score > bestScore_) {
      best_ = window_;
      bestScore_ = score;
    }
  }
  const std::deque<StretchFrame>& frames() const { return best_; }

 private:
  using Score = std::pair<std::int64_t, std::int64_t>;  // flips, then errors
  static Score scoreOf(const std::deque<StretchFrame>& frames) {
    Score s{0, 0};
    for (const StretchFrame& f : frames) {
      s.first += f.flips;
      s.second += f.errors;
    }
    return s;
  }

  std::size_t length_;
  std::deque<StretchFrame> window_, best_;
  Score bestScore_{-1, -1};
};

}  // namespace shadowfit
