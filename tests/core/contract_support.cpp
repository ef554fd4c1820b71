#include "contract_support.hpp"

#include <gtest/gtest.h>

namespace shadowfit::test {
namespace {

GLint resourceProperty(GLuint program, GLenum interface, const std::string& name, GLenum property) {
  const GLuint index = glGetProgramResourceIndex(program, interface, name.c_str());
  if (index == GL_INVALID_INDEX) return -1;
  GLint value = -1;
  glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &value);
  return value;
}

}  // namespace

void expectBlockMatches(GLuint program, GLenum blockInterface, GLenum memberInterface, const std::string& block, MemberNames names,
                        std::size_t size, const std::vector<MemberOffset>& members) {
  const std::string prefix = names == MemberNames::Qualified ? block + "." : "";
  const GLint bytes = resourceProperty(program, blockInterface, block, GL_BUFFER_DATA_SIZE);
  ASSERT_GE(bytes, 0) << block << " is not an active block";
  if (size > 0) {
    EXPECT_EQ(static_cast<std::size_t>(bytes), size) << block << "'s size";
  }
  for (const MemberOffset& m : members) {
    const GLint offset = resourceProperty(program, memberInterface, prefix + m.name, GL_OFFSET);
    if (offset < 0) {
      ADD_FAILURE() << block << ": " << prefix << m.name << " is not in the block (renamed, or inactive)";
    } else {
      EXPECT_EQ(static_cast<std::size_t>(offset), m.offset) << block << ": " << prefix << m.name;
    }
  }
}

void expectArrayStride(GLuint program, const std::string& member, std::size_t stride) {
  const GLint value = resourceProperty(program, GL_BUFFER_VARIABLE, member, GL_TOP_LEVEL_ARRAY_STRIDE);
  ASSERT_GE(value, 0) << member << " is not a storage block's member";
  EXPECT_EQ(static_cast<std::size_t>(value), stride) << member << "'s stride";
}

}  // namespace shadowfit::test
