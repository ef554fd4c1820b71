// The shader files under shaders/, embedded at build time by cmake/EmbedShaders.cmake.
#pragma once

#include <span>

namespace shadowfit::gl {

struct EmbeddedShader {
  const char* path;    // relative to shaders/, e.g. "common/frame.glsl"
  const char* source;
};

std::span<const EmbeddedShader> embeddedShaders();

}  // namespace shadowfit::gl
