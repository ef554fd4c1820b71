#include "lamps/lamp_allocation.hpp"

#include "lamps/lamp_slot_gpu.hpp"
#include "shadow/glsl_defines.hpp"

#include <cmath>
#include <cstdint>

namespace shadowfit {
LampAllocation::LampAllocation(const gl::ShaderLibrary& shaders, const GpuBindings& bindings) : bindings_(bindings) {
  program_ = shaders.build({{GL_COMPUTE_SHADER, "shadowfit/lamp_allocate.comp"}}, bindingDefines(bindings));
  counters_ = gl::createStorageBuffer(2 * sizeof(std::uint32_t), GL_DYNAMIC_STORAGE_BIT);
  setCounters(0, 0);
}

std::pair<long long, long long> LampAllocation::counters() const {
  std::uint32_t c[2] = {0, 0};
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glGetNamedBufferSubData(counters_.id(), 0, sizeof(c), c);
  return {c[0], c[1]};
}

void LampAllocation::setCounters(long long filled, long long hits) {
  const std::uint32_t c[2] = {static_cast<std::uint32_t>(filled), static_cast<std::uint32_t>(hits)};
  glNamedBufferSubData(counters_.id(), 0, sizeof(c), c);
}

void LampAllocation::run(int atlasSide, bool holdStill, bool cached) {
  glUseProgram(program_.id());
  glProgramUniform1i(program_.id(), SHADOWFIT_LOC_LAMP_ATLAS_SIDE, atlasSide);
  glProgramUniform1i(program_.id(), SHADOWFIT_LOC_LAMP_CACHE_ON, cached ? 1 : 0);
  glProgramUniform1i(program_.id(), SHADOWFIT_LOC_LAMP_HOLD_STILL, holdStill ? 1 : 0);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, bindings_.lampCountersBlock, counters_.id());
  glDispatchCompute(1, 1, 1);
  // The caster draws read the records as vertex-stage storage, the lookups as fragment-stage.
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
}

LampAllocation::Read LampAllocation::readLayout(GLuint slotBuffer, std::span<const Light> lamps, std::span<const int> faceCounts,
                                                int atlasSide) {
  Read out;
  out.layout.side = atlasSide;
  out.layout.layers = 1;
  std::vector<LampSlotGpu> records(6 * lamps.size());
  if (!records.empty()) {
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glGetNamedBufferSubData(slotBuffer, 0, static_cast<GLsizeiptr>(records.size() * sizeof(LampSlotGpu)), records.data());
  }
  const float side = static_cast<float>(atlasSide);
  for (std::size_t k = 0; k < lamps.size(); ++k) {
    bool seen = false;
    for (int f = 0; f < 6; ++f) {
      const std::size_t i = 6 * k + static_cast<std::size_t>(f);
      seen = seen || (i < faceCounts.size() && faceCounts[i] > 0);
      const LampSlotGpu& r = records[i];
      if (f >= lampFaceCount(lamps[k]) || r.params.z <= 0.0f) continue;
      LampSlot slot;
      slot.lamp = static_cast<int>(k);
      slot.face = f;
      slot.x = static_cast<int>(std::lround(r.rect.x * side));
      slot.y = static_cast<int>(std::lround(r.rect.y * side));
      slot.size = static_cast<int>(r.params.z);
      slot.crop = r.crop;
      slot.requested = static_cast<int>(r.state.x);
      out.layout.slots.push_back(slot);
      out.views.push_back({r.clipFromWorld, r.params.y});
    }
    out.layout.inView += seen ? 1 : 0;
  }
  finishFaceSlots(out.layout, lamps.size());
  return out;
}

}  // namespace shadowfit
