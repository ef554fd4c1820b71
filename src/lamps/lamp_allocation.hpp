// fit-atlas's slots on the GPU (shaders/shadowfit/lamp_allocate.comp): one dispatch turns the one
// reduction's figures (lamp_reduction.hpp) into slots and their views, fitAtlasLayout's rule
// (lamp_fit_atlas.hpp) step for step, written to the slot buffer at record 6 k + f (a side of 0
// for a face without a slot), where the caster draws (shadowfit/lamp_caster.glsl) and the lookups
// (shadowfit/lamps.glsl) read them. The CPU never learns the layout on the frame's path; readLayout()
// gives it to the metrics and the tests afterwards.
#pragma once

#include "gl/gl_handles.hpp"
#include "gl/shader_library.hpp"
#include "lamps/lamp_layout.hpp"

#include <span>
#include <utility>
#include <vector>

namespace shadowfit {

class LampAllocation {
 public:
  // Needs a current context; `shaders` holds lamp_allocate.comp (the core's library).
  LampAllocation(const gl::ShaderLibrary& shaders, const GpuBindings& bindings);
  // With the lamp buffer, the reduction's views and figures (LampReduction::run leaves them
  // bound) and `slotBuffer` (6 records per lamp, last frame's until this run) bound where the
  // shader reads and writes them. `holdStill`: snap and hysteresis (fitAtlasLayout's); `cached`:
  // mark the slots that hold last frame's view at last frame's place (their static depth comes
  // from the cache) and count them.
  void run(int atlasSide, bool holdStill, bool cached);
  // Since construction (or the last set): slots written, and of them those from the cache. A
  // read-back of two numbers.
  std::pair<long long, long long> counters() const;
  void setCounters(long long filled, long long hits);

  // The slots a run wrote (record 6 k + f of `slotBuffer`), as a LampLayout of one layer in lamp
  // and face order (with each slot's request), and their views; `inView` from
  // `faceCounts` (6 per lamp: a lamp is in view when a face kept a pixel). A read-back: a stall.
  struct Read {
    LampLayout layout;
    std::vector<LampView> views;
  };
  static Read readLayout(GLuint slotBuffer, std::span<const Light> lamps, std::span<const int> faceCounts, int atlasSide);

 private:
  GpuBindings bindings_;
  gl::Program program_;
  gl::Buffer counters_;
};

}  // namespace shadowfit
