// GPU timings per pass (GL_TIME_ELAPSED), kept in a ring of frames and read only once the GPU
// says a frame's queries are available, so timing never stalls the pipeline. A frame whose ring
// slot is still pending when it comes round again goes untimed instead of waiting.
#pragma once

#include "gl/gl_handles.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace shadowfit {

// Reduce covers the reduction and the one-invocation fit dispatch (and, for --reduce cpu, the
// readback stall); Shading covers the camera pass and the inset.
enum class Pass { Animate, Coarse, PrePass, Reduce, Shadow, LampCoarse, LampReduce, Lamps, Shading, Count };
inline constexpr std::size_t kPassCount = static_cast<std::size_t>(Pass::Count);
const char* toString(Pass pass);

struct PassTimes {
  std::array<std::optional<double>, kPassCount> ms;  // empty for passes the frame did not run
  std::uint64_t frame = 0;                            // the frame's number, from 0
  double gpuTotalMs() const;
};

class PassTimers {
 public:
  explicit PassTimers(std::size_t ringFrames = 4);

  // Disabled timers issue no queries (on llvmpipe the queries themselves can double a frame's time,
  // so `bench` times frames without them and passes with them).
  void setEnabled(bool enabled) { enabled_ = enabled; }
  bool enabled() const { return enabled_; }

  void beginFrame();
  void begin(Pass pass);
  void end(Pass pass);
  void endFrame();
  // Frames whose results have arrived since the last call, oldest first. Never waits.
  std::vector<PassTimes> collect();
  // Blocks until every issued frame has arrived (end of a benchmark), then collects.
  std::vector<PassTimes> drain();

  std::uint64_t framesUntimed() const { return untimed_; }
  // Result reads issued while a query was not yet available (the ring's invariant keeps it 0).
  std::uint64_t prematureReads() const { return premature_; }

 private:
  struct Slot {
    std::array<gl::TimerQuery, kPassCount> queries;
    std::array<bool, kPassCount> used{};
    bool pending = false;
    bool timing = false;  // this frame's queries are being recorded
    std::uint64_t frame = 0;
  };
  bool slotReady(const Slot& slot) const;
  PassTimes read(Slot& slot);

  std::vector<Slot> ring_;
  std::size_t current_ = 0;
  std::uint64_t frame_ = 0;
  std::uint64_t untimed_ = 0;
  std::uint64_t premature_ = 0;
  std::optional<Pass> open_;
  bool enabled_ = true;
};

}  // namespace shadowfit
