#include "gl_program.hpp"

#include <gtest/gtest.h>

namespace shadowfit::test {

GLuint compileShader(GLenum type, const std::string& text, std::string& log) {
  const GLuint shader = glCreateShader(type);
  const char* source = text.c_str();
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok) return shader;
  char buffer[4096] = {};
  glGetShaderInfoLog(shader, sizeof(buffer), nullptr, buffer);
  log = buffer;
  glDeleteShader(shader);
  return 0;
}

GLuint linkProgram(const std::vector<std::pair<GLenum, std::string>>& stages) {
  const GLuint program = glCreateProgram();
  bool compiled = true;
  for (const auto& [type, text] : stages) {
    std::string log;
    const GLuint shader = compileShader(type, text, log);
    if (!shader) {
      ADD_FAILURE() << log;
      compiled = false;
      continue;
    }
    glAttachShader(program, shader);
    glDeleteShader(shader);
  }
  GLint linked = 0;
  if (compiled) {
    glLinkProgram(program);
    glGetProgramiv(program, GL_LINK_STATUS, &linked);
    if (!linked) ADD_FAILURE() << "link";
  }
  if (linked) return program;
  glDeleteProgram(program);
  return 0;
}

}  // namespace shadowfit::test
