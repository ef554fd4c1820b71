// Reading GPU results back without ever waiting: a ring of copies of a part of a buffer, each
// with the fence of the frame that queued it, taken once the GPU has finished it (a frame or two
// late). LightFitter::recentLayers() reads its crops so; CoarseSkip its keep share.
#pragma once

#include "gl/gl_handles.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace shadowfit::gl {

class FencedReadback {
 public:
  explicit FencedReadback(std::size_t bytes) : bytes_(bytes) {}
  ~FencedReadback();
  FencedReadback(const FencedReadback&) = delete;
  FencedReadback& operator=(const FencedReadback&) = delete;

  // Hands `use` every copy the GPU has finished, oldest first, with the tag it was queued with.
  void takeFinished(const std::function<void(const std::vector<std::uint8_t>& data, int tag)>& use);
  // Queues a copy of `bytes` of `source` from `offset`, tagged; false (nothing queued) while the
  // ring's next slot is still in flight.
  bool queue(GLuint source, std::size_t offset, int tag);

 private:
  struct Copy {
    Buffer buffer;
    GLsync fence = nullptr;
    int tag = 0;
  };
  std::size_t bytes_;
  std::array<Copy, 3> copies_;
  std::size_t next_ = 0;
};

}  // namespace shadowfit::gl
