// Compiling and linking the tests' own GL programs (an engine's shaders, probes of the contract):
// shared by the core's tests and the testbed's.
#pragma once

#include <epoxy/gl.h>

#include <string>
#include <utility>
#include <vector>

namespace shadowfit::test {

// A compiled shader of `type`, or 0 with the driver's log in `log`.
GLuint compileShader(GLenum type, const std::string& text, std::string& log);

// The linked program of `stages` (type, source), or 0 with a test failure naming the stage's log
// or the link.
GLuint linkProgram(const std::vector<std::pair<GLenum, std::string>>& stages);

}  // namespace shadowfit::test
