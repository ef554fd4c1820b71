// Thin RAII owners of OpenGL object names: each deletes its object when it goes away and can be
// moved, not copied. They add nothing else; call GL directly with .id().
#pragma once

#include <epoxy/gl.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace shadowfit::gl {

// Deleter policies: how one kind of object is deleted.
struct BufferDeleter { static void destroy(GLuint id) { glDeleteBuffers(1, &id); } };
struct TextureDeleter { static void destroy(GLuint id) { glDeleteTextures(1, &id); } };
struct FramebufferDeleter { static void destroy(GLuint id) { glDeleteFramebuffers(1, &id); } };
struct VertexArrayDeleter { static void destroy(GLuint id) { glDeleteVertexArrays(1, &id); } };
struct SamplerDeleter { static void destroy(GLuint id) { glDeleteSamplers(1, &id); } };
struct QueryDeleter { static void destroy(GLuint id) { glDeleteQueries(1, &id); } };
struct ProgramDeleter { static void destroy(GLuint id) { glDeleteProgram(id); } };
struct ShaderDeleter { static void destroy(GLuint id) { glDeleteShader(id); } };

template <typename Deleter>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint id) : id_(id) {}
  ~Handle() { reset(); }
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_ != 0) Deleter::destroy(id_);
    id_ = 0;
  }

 private:
  GLuint id_ = 0;
};

using Buffer = Handle<BufferDeleter>;
using Texture = Handle<TextureDeleter>;
using Framebuffer = Handle<FramebufferDeleter>;
using VertexArray = Handle<VertexArrayDeleter>;
using Sampler = Handle<SamplerDeleter>;
using Query = Handle<QueryDeleter>;
using Program = Handle<ProgramDeleter>;
using Shader = Handle<ShaderDeleter>;

// Creation through the GL 4.5 direct-state-access entry points.
inline Buffer createBuffer() { GLuint id = 0; glCreateBuffers(1, &id); return Buffer(id); }
inline Texture createTexture(GLenum target) { GLuint id = 0; glCreateTextures(target, 1, &id); return Texture(id); }
inline Framebuffer createFramebuffer() { GLuint id = 0; glCreateFramebuffers(1, &id); return Framebuffer(id); }
inline VertexArray createVertexArray() { GLuint id = 0; glCreateVertexArrays(1, &id); return VertexArray(id); }
inline Sampler createSampler() { GLuint id = 0; glCreateSamplers(1, &id); return Sampler(id); }
inline Query createQuery(GLenum target) { GLuint id = 0; glCreateQueries(target, 1, &id); return Query(id); }

// A buffer with immutable storage: `bytes` bytes left for the GPU (or glNamedBufferSubData, with
// GL_DYNAMIC_STORAGE_BIT) to write, or a copy of `data`. Empty data still gets one element's room:
// GL refuses storage of size 0.
inline Buffer createStorageBuffer(GLsizeiptr bytes, GLbitfield flags = 0) {
  Buffer buffer = createBuffer();
  glNamedBufferStorage(buffer.id(), bytes, nullptr, flags);
  return buffer;
}
template <typename T>
Buffer createStorageBuffer(const std::vector<T>& data, GLbitfield flags = 0) {
  Buffer buffer = createBuffer();
  glNamedBufferStorage(buffer.id(), static_cast<GLsizeiptr>(std::max<std::size_t>(data.size(), 1) * sizeof(T)),
                       data.empty() ? nullptr : data.data(), flags);
  return buffer;
}

// A GL_TIME_ELAPSED query around a stretch of GL commands. Results are read without waiting:
// resultReady() says whether the GPU has answered yet.
class TimerQuery {
 public:
  TimerQuery() : query_(createQuery(GL_TIME_ELAPSED)) {}
  void begin() { glBeginQuery(GL_TIME_ELAPSED, query_.id()); }
  void end() { glEndQuery(GL_TIME_ELAPSED); }
  bool resultReady() const {
    GLint available = GL_FALSE;
    glGetQueryObjectiv(query_.id(), GL_QUERY_RESULT_AVAILABLE, &available);
    return available == GL_TRUE;
  }
  // Nanoseconds; call only once resultReady() is true, or it waits for the GPU.
  GLuint64 resultNs() const {
    GLuint64 ns = 0;
    glGetQueryObjectui64v(query_.id(), GL_QUERY_RESULT, &ns);
    return ns;
  }

 private:
  Query query_;
};

}  // namespace shadowfit::gl
