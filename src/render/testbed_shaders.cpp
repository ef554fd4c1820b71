#include "render/testbed_shaders.hpp"

namespace shadowfit::gl {

ShaderLibrary testbedShaderLibrary() { return ShaderLibrary({coreShaders(), testbedShaders()}); }

}  // namespace shadowfit::gl
