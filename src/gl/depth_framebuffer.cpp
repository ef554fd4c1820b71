#include "gl/depth_framebuffer.hpp"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace shadowfit::gl {
namespace {

const char* framebufferStatusName(GLenum status) {
  switch (status) {
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS: return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
    default: return "unknown";
  }
}

}  // namespace

void requireCompleteFramebuffer(GLuint framebuffer, const char* what) {
  const GLenum status = glCheckNamedFramebufferStatus(framebuffer, GL_FRAMEBUFFER);
  if (status == GL_FRAMEBUFFER_COMPLETE) return;
  bool outOfMemory = false;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) outOfMemory = outOfMemory || e == GL_OUT_OF_MEMORY;
  if (outOfMemory) throw std::runtime_error(std::string("out of GPU memory for the ") + what + " framebuffer");
  char hex[16];
  std::snprintf(hex, sizeof(hex), "0x%04X", status);
  throw std::runtime_error(std::string("the ") + what + " framebuffer is incomplete (status " + hex + " " +
                           framebufferStatusName(status) + ")");
}

Framebuffer createDepthFramebuffer(GLuint arrayTexture, int layer, const char* what) {
  Framebuffer framebuffer = createFramebuffer();
  if (layer < 0)
    glNamedFramebufferTexture(framebuffer.id(), GL_DEPTH_ATTACHMENT, arrayTexture, 0);
  else
    glNamedFramebufferTextureLayer(framebuffer.id(), GL_DEPTH_ATTACHMENT, arrayTexture, 0, layer);
  glNamedFramebufferDrawBuffer(framebuffer.id(), GL_NONE);
  glNamedFramebufferReadBuffer(framebuffer.id(), GL_NONE);
  requireCompleteFramebuffer(framebuffer.id(), what);
  return framebuffer;
}

}  // namespace shadowfit::gl
