// Reading a GLSL block's layout from the driver (glGetProgramResourceiv) to hold it against its
// C++ mirror: shared by the core's contract test and the testbed's (programs: gl_program.hpp).
#pragma once

#include <epoxy/gl.h>

#include <cstddef>
#include <string>
#include <vector>

namespace shadowfit::test {

// A member by its GLSL name inside the block ("nearPlane", "layers[1].cropBias") and its C++ offset.
struct MemberOffset {
  std::string name;
  std::size_t offset;
};

// How GL names a block's members: "BLOCK.NAME" when the block has an instance name, else "NAME".
enum class MemberNames { Qualified, Bare };

// The block `block` of `blockInterface` (GL_UNIFORM_BLOCK, GL_SHADER_STORAGE_BLOCK) is `size` bytes
// (0: skip, a runtime-sized array's block) and each member of `memberInterface` (GL_UNIFORM,
// GL_BUFFER_VARIABLE) sits at its offset; test failures name each that does not.
void expectBlockMatches(GLuint program, GLenum blockInterface, GLenum memberInterface, const std::string& block, MemberNames names,
                        std::size_t size, const std::vector<MemberOffset>& members);

// A storage block's array member (its GL name, e.g. "lamps[0].positionReach") strides `stride` bytes
// per element.
void expectArrayStride(GLuint program, const std::string& member, std::size_t stride);

}  // namespace shadowfit::test
