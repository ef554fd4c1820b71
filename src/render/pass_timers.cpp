#include "render/pass_timers.hpp"

#include <algorithm>

namespace shadowfit {

const char* toString(Pass pass) {
  switch (pass) {
    case Pass::Animate: return "animate";
    case Pass::Coarse: return "coarse";
    case Pass::PrePass: return "pre-pass";
    case Pass::Reduce: return "reduce+fit";
    case Pass::Shadow: return "shadow";
    case Pass::LampCoarse: return "lamp-coarse";
    case Pass::LampReduce: return "lamp-reduce";
    case Pass::Lamps: return "lamps";
    case Pass::Shading: return "shading";
    case Pass::Count: break;
  }
  return "?";
}

double PassTimes::gpuTotalMs() const {
  double total = 0.0;
  for (const std::optional<double>& t : ms) total += t.value_or(0.0);
  return total;
}

PassTimers::PassTimers(std::size_t ringFrames) : ring_(std::max<std::size_t>(ringFrames, 1)) {}

void PassTimers::beginFrame() {
  Slot& slot = ring_[current_];
  if (!enabled_) {
    slot.timing = false;
    return;
  }
  // Reuse a slot only once its previous frame has been read; otherwise this frame goes untimed.
  slot.timing = !slot.pending;
  if (!slot.timing) {
    ++untimed_;
    return;
  }
  slot.used.fill(false);
  slot.frame = frame_;
}

void PassTimers::begin(Pass pass) {
  Slot& slot = ring_[current_];
  if (!slot.timing || open_) return;
  slot.queries[static_cast<std::size_t>(pass)].begin();
  slot.used[static_cast<std::size_t>(pass)] = true;
  open_ = pass;
}

void PassTimers::end(Pass pass) {
  Slot& slot = ring_[current_];
  if (!slot.timing || open_ != pass) return;
  slot.queries[static_cast<std::size_t>(pass)].end();
  open_.reset();
}

void PassTimers::endFrame() {
  Slot& slot = ring_[current_];
  if (slot.timing) slot.pending = true;
  slot.timing = false;
  ++frame_;
  if (!enabled_) return;  // an untimed frame keeps its slot for the next timed one
  current_ = (current_ + 1) % ring_.size();
}

bool PassTimers::slotReady(const Slot& slot) const {
  for (std::size_t p = 0; p < kPassCount; ++p)
    if (slot.used[p] && !slot.queries[p].resultReady()) return false;
  return true;
}

PassTimes PassTimers::read(Slot& slot) {
  PassTimes times;
  times.frame = slot.frame;
  for (std::size_t p = 0; p < kPassCount; ++p) {
    if (!slot.used[p]) continue;
    if (!slot.queries[p].resultReady()) ++premature_;
    times.ms[p] = static_cast<double>(slot.queries[p].resultNs()) * 1e-6;
  }
  slot.pending = false;
  return times;
}

std::vector<PassTimes> PassTimers::collect() {
  std::vector<PassTimes> out;
  // Oldest first: the slots after the current one in ring order.
  for (std::size_t k = 0; k < ring_.size(); ++k) {
    Slot& slot = ring_[(current_ + k) % ring_.size()];
    if (slot.pending && slotReady(slot)) out.push_back(read(slot));
  }
  std::sort(out.begin(), out.end(), [](const PassTimes& a, const PassTimes& b) { return a.frame < b.frame; });
  return out;
}

std::vector<PassTimes> PassTimers::drain() {
  glFinish();
  return collect();
}

}  // namespace shadowfit
