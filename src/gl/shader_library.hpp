// Builds GL programs from the embedded shader files. A file may pull in another with
//   #include "common/name.glsl"
// (each file at most once per shader; cycles are harmless). #line directives keep the driver's line
// numbers true, and compile logs are rewritten to name the file and line: "shading.frag:12(5): ...".
#pragma once

#include "gl/embedded_shaders.hpp"
#include "gl/gl_handles.hpp"

#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace shadowfit::gl {

class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ShaderStage {
  GLenum type;       // GL_VERTEX_SHADER, GL_FRAGMENT_SHADER, GL_COMPUTE_SHADER, ...
  std::string path;  // a file under shaders/
};

struct PreprocessedShader {
  std::string text;
  std::vector<std::string> files;  // files[i] is GLSL source-string number i in #line directives
};

// How preprocess() treats an #include of a file the library does not hold: a text is expanded in
// its place (its own includes resolved the same way), nullopt leaves the line as written (for the
// engine's own include handling). May throw ShaderError to refuse the name.
using ForeignInclude = std::function<std::optional<std::string>(std::string_view path)>;

class ShaderLibrary {
 public:
  // The core library's embedded files (coreShaders()).
  ShaderLibrary();
  // Several embedded tables (the testbed adds its own to the core's).
  explicit ShaderLibrary(std::initializer_list<std::span<const EmbeddedShader>> tables);
  // Any other set of files, keyed by path (tests use this).
  explicit ShaderLibrary(std::map<std::string, std::string, std::less<>> sources);

  // `defines` is GLSL text inserted right after the root file's #version line. Without `foreign`,
  // an include of a file it does not hold throws ShaderError.
  PreprocessedShader preprocess(std::string_view path, std::string_view defines = {}, const ForeignInclude& foreign = {}) const;
  // Compiles and links; throws ShaderError naming file and line on failure.
  Program build(std::initializer_list<ShaderStage> stages, std::string_view defines = {}) const;

  // Rewrites a driver's info log so that source-string numbers become file names (Mesa
  // "0:12(5):", NVIDIA "0(12) :", AMD "ERROR: 0:12:").
  static std::string translateLog(std::string_view log, const std::vector<std::string>& files);

 private:
  const std::string& source(std::string_view path) const;

  std::map<std::string, std::string, std::less<>> sources_;
};

}  // namespace shadowfit::gl
