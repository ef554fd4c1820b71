// The testbed's shaders (shaders/ outside shaders/shadowfit/), embedded at build time, and a
// shader library that finds both them and the core library's files.
#pragma once

#include "gl/embedded_shaders.hpp"
#include "gl/shader_library.hpp"

#include <span>

namespace shadowfit::gl {

std::span<const EmbeddedShader> testbedShaders();
// The testbed's and the core's files together: what every testbed program is built from.
ShaderLibrary testbedShaderLibrary();

}  // namespace shadowfit::gl
