#include "shadow/layer_readback.hpp"

#include "shadow/light_block.hpp"

namespace shadowfit {

LayerReadback::~LayerReadback() {
  for (Copy& c : copies_)
    if (c.fence) glDeleteSync(c.fence);
}

std::optional<std::vector<LightLayer>> LayerReadback::next(GLuint lightBuffer) {
  // Oldest first: take every copy the GPU has finished, newest last.
  for (std::size_t k = 0; k < copies_.size(); ++k) {
    Copy& c = copies_[(next_ + k) % copies_.size()];
    if (!c.fence) continue;
    const GLenum state = glClientWaitSync(c.fence, 0, 0);
    if (state != GL_ALREADY_SIGNALED && state != GL_CONDITION_SATISFIED) continue;
    FittedLightGpu g{};
    glGetNamedBufferSubData(c.buffer.id(), 0, sizeof(g), &g);  // finished: no wait
    latest_ = layersOf(g);
    glDeleteSync(c.fence);
    c.fence = nullptr;
  }
  Copy& c = copies_[next_];
  if (!c.fence) {  // else this slot is still in flight: skip this frame's copy
    if (!c.buffer) c.buffer = gl::createStorageBuffer(sizeof(FittedLightGpu), GL_DYNAMIC_STORAGE_BIT);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glCopyNamedBufferSubData(lightBuffer, c.buffer.id(), 0, 0, sizeof(FittedLightGpu));
    c.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
    next_ = (next_ + 1) % copies_.size();
  }
  return latest_;
}

}  // namespace shadowfit
