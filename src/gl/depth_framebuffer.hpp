// Framebuffers the library's depth passes draw into, checked complete (a one-line error naming
// the pass, or out of GPU memory).
#pragma once

#include "gl/gl_handles.hpp"

#include <epoxy/gl.h>

namespace shadowfit::gl {

// Throws std::runtime_error unless `framebuffer` is complete: "the WHAT framebuffer is incomplete
// (status 0x8CD6 GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT)", or "out of GPU memory for the WHAT
// framebuffer" when the context reports GL_OUT_OF_MEMORY (an attachment too large to allocate).
void requireCompleteFramebuffer(GLuint framebuffer, const char* what);

// A depth-only framebuffer (no colour draw or read buffer) on layer `layer` of `arrayTexture`, or
// on all its layers (layered rendering) for -1; checked complete as the WHAT framebuffer.
Framebuffer createDepthFramebuffer(GLuint arrayTexture, int layer, const char* what);

}  // namespace shadowfit::gl
