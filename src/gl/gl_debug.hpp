// KHR_debug output routed to the library log (Debug builds ask for a debug context).
#pragma once

namespace shadowfit::gl {

// Enables synchronous debug output on the current context and sends every message to the log.
void installDebugOutput();

}  // namespace shadowfit::gl

#include "gl/gl_handles.hpp"

#include <epoxy/gl.h>

#include <cstdint>

namespace shadowfit::gl {

// Throws std::runtime_error unless `framebuffer` is complete: "the WHAT framebuffer is incomplete
// (status 0x8CD6 GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT)", or "out of GPU memory for the WHAT
// framebuffer" when the context reports GL_OUT_OF_MEMORY (an attachment too large to allocate).
void requireCompleteFramebuffer(GLuint framebuffer, const char* what);

// A depth-only framebuffer (no colour draw or read buffer) on layer `layer` of `arrayTexture`, or
// on all its layers (layered rendering) for -1; checked complete as the WHAT framebuffer.
Framebuffer createDepthFramebuffer(GLuint arrayTexture, int layer, const char* what);

// Free GPU memory in bytes as the driver reports it (GL_NVX_gpu_memory_info on NVIDIA,
// GL_ATI_meminfo on AMD), or 0 when it reports none (Mesa's llvmpipe, whose textures live in host
// memory). Needs a current context.
std::uint64_t availableGpuMemoryBytes();

}  // namespace shadowfit::gl
