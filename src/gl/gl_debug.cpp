#include "gl/gl_debug.hpp"

#include "util/log.hpp"

#include <epoxy/gl.h>

#include <cstdio>
#include <stdexcept>
#include <string>

namespace shadowfit::gl {
namespace {

const char* severityName(GLenum severity) {
  switch (severity) {
    case GL_DEBUG_SEVERITY_HIGH: return "high";
    case GL_DEBUG_SEVERITY_MEDIUM: return "medium";
    case GL_DEBUG_SEVERITY_LOW: return "low";
    default: return "note";
  }
}

void GLAPIENTRY onDebugMessage(GLenum /*source*/, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void* /*user*/) {
  std::string line = "gl [";
  line += severityName(severity);
  line += type == GL_DEBUG_TYPE_ERROR ? ", error" : "";
  line += ", id " + std::to_string(id) + "] ";
  line.append(message, length > 0 ? static_cast<size_t>(length) : std::char_traits<char>::length(message));
  const bool serious = severity == GL_DEBUG_SEVERITY_HIGH || type == GL_DEBUG_TYPE_ERROR;
  log::write(serious ? log::Level::Warn : log::Level::Debug, line);
}

}  // namespace

void installDebugOutput() {
  if (!epoxy_has_gl_extension("GL_KHR_debug") && epoxy_gl_version() < 43) return;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(onDebugMessage, nullptr);
  glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
}


std::uint64_t availableGpuMemoryBytes() {
  // Both extensions report KiB. NVX: GPU_MEMORY_INFO_CURRENT_AVAILABLE_VIDMEM_NVX; ATI:
  // TEXTURE_FREE_MEMORY_ATI, whose first value is the free total of the pool textures use.
  constexpr GLenum kNvxCurrentAvailableVidmem = 0x9049;
  constexpr GLenum kAtiTextureFreeMemory = 0x87FC;
  GLint kib[4] = {0, 0, 0, 0};
  if (epoxy_has_gl_extension("GL_NVX_gpu_memory_info")) glGetIntegerv(kNvxCurrentAvailableVidmem, kib);
  else if (epoxy_has_gl_extension("GL_ATI_meminfo")) glGetIntegerv(kAtiTextureFreeMemory, kib);
  return kib[0] > 0 ? static_cast<std::uint64_t>(kib[0]) * 1024 : 0;
}

}  // namespace shadowfit::gl
