// GLSL files embedded at build time by cmake/EmbedShaders.cmake.
#pragma once

#include <span>

namespace shadowfit::gl {

struct EmbeddedShader {
  const char* path;    // its name for #include, e.g. "shadowfit/light_space.glsl"
  const char* source;
};

// The core library's files: shaders/shadowfit/ and include/shadowfit/gpu_contract.h, under
// "shadowfit/".
std::span<const EmbeddedShader> coreShaders();

}  // namespace shadowfit::gl
