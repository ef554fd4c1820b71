#include "lamps/lamp_coarse.hpp"

#include "gl/depth_framebuffer.hpp"
#include "lamps/lamp_slot_gpu.hpp"

#include <cmath>

namespace shadowfit {
namespace {

int columnsFor(std::size_t lampCount) {
  return static_cast<int>(std::ceil(std::sqrt(static_cast<double>(std::max<std::size_t>(6 * lampCount, 1)))));
}

}  // namespace

int lampCoarseSide(std::size_t lampCount) { return columnsFor(lampCount) * kLampCoarseFaceSide; }

LampCoarseAtlas::LampCoarseAtlas(const GpuBindings& bindings, std::size_t lampCount) : bindings_(bindings) {
  const std::size_t records = std::max<std::size_t>(6 * lampCount, 1);
  columns_ = columnsFor(lampCount);
  side_ = lampCoarseSide(lampCount);
  depth_ = gl::createTexture(GL_TEXTURE_2D_ARRAY);
  glTextureStorage3D(depth_.id(), 1, GL_DEPTH_COMPONENT32F, side_, side_, 1);
  framebuffer_ = gl::createDepthFramebuffer(depth_.id(), 0, "lamp coarse atlas");
  records_ = gl::createStorageBuffer(static_cast<GLsizeiptr>(records * sizeof(LampSlotGpu)), GL_DYNAMIC_STORAGE_BIT);
}

void LampCoarseAtlas::update(std::span<const Light> lamps, std::span<const float> reach) {
  std::vector<LampSlotGpu> records(6 * lamps.size(), LampSlotGpu{});
  for (std::size_t k = 0; k < lamps.size(); ++k)
    for (int f = 0; f < lampFaceCount(lamps[k]); ++f) {
      const int cell = static_cast<int>(6 * k) + f;
      LampSlot slot;
      slot.lamp = static_cast<int>(k);
      slot.face = f;
      slot.x = (cell % columns_) * kLampCoarseFaceSide;
      slot.y = (cell / columns_) * kLampCoarseFaceSide;
      slot.size = kLampCoarseFaceSide;
      records[static_cast<std::size_t>(cell)] = lampSlotRecord(slot, lampSlotView(lamps[k], slot, reach[k]), side_);
    }
  if (!records.empty())
    glNamedBufferSubData(records_.id(), 0, static_cast<GLsizeiptr>(records.size() * sizeof(LampSlotGpu)), records.data());
}

void LampCoarseAtlas::render(std::span<const std::pair<int, int>> faces, const DrawCasters& drawStatic,
                             const DrawCasters& drawMoving) const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, bindings_.lampSlotBlock, records_.id());
  glViewport(0, 0, side_, side_);
  const float far = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &far);
  for (const auto& [lamp, record] : faces) {
    drawStatic(lamp, record);
    drawMoving(lamp, record);
  }
}

void LampCoarseAtlas::bindForReduction(GLuint compareSampler) const {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, bindings_.lampCoarseSlotBlock, records_.id());
  glBindTextureUnit(bindings_.lampMapUnit, depth_.id());
  glBindSampler(bindings_.lampMapUnit, compareSampler);
}

}  // namespace shadowfit
