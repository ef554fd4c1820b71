#include "gl/fenced_readback.hpp"

namespace shadowfit::gl {

FencedReadback::~FencedReadback() {
  for (Copy& c : copies_)
    if (c.fence) glDeleteSync(c.fence);
}

void FencedReadback::takeFinished(const std::function<void(const std::vector<std::uint8_t>& data, int tag)>& use) {
  std::vector<std::uint8_t> data(bytes_);
  for (std::size_t k = 0; k < copies_.size(); ++k) {  // oldest first: the slot after the newest
    Copy& c = copies_[(next_ + k) % copies_.size()];
    if (!c.fence) continue;
    const GLenum state = glClientWaitSync(c.fence, 0, 0);
    if (state != GL_ALREADY_SIGNALED && state != GL_CONDITION_SATISFIED) continue;
    glGetNamedBufferSubData(c.buffer.id(), 0, static_cast<GLsizeiptr>(bytes_), data.data());  // finished: no wait
    glDeleteSync(c.fence);
    c.fence = nullptr;
    use(data, c.tag);
  }
}

bool FencedReadback::queue(GLuint source, std::size_t offset, int tag) {
  Copy& c = copies_[next_];
  if (c.fence) return false;
  if (!c.buffer) c.buffer = createStorageBuffer(static_cast<GLsizeiptr>(bytes_), GL_DYNAMIC_STORAGE_BIT);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  glCopyNamedBufferSubData(source, c.buffer.id(), static_cast<GLintptr>(offset), 0, static_cast<GLsizeiptr>(bytes_));
  c.fence = glFenceSync(GL_SYNC_GPU_COMMANDS_COMPLETE, 0);
  c.tag = tag;
  next_ = (next_ + 1) % copies_.size();
  return true;
}

}  // namespace shadowfit::gl
