// KHR_debug output routed to the library log (Debug builds ask for a debug context).
#pragma once

namespace shadowfit::gl {

// Enables synchronous debug output on the current context and sends every message to the log.
void installDebugOutput();

}  // namespace shadowfit::gl

#include <epoxy/gl.h>

namespace shadowfit::gl {

// Throws std::runtime_error unless `framebuffer` is complete: "the WHAT framebuffer is incomplete
// (status 0x8CD6 GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT)", or "out of GPU memory for the WHAT
// framebuffer" when the context reports GL_OUT_OF_MEMORY (an attachment too large to allocate).
void requireCompleteFramebuffer(GLuint framebuffer, const char* what);

}  // namespace shadowfit::gl
