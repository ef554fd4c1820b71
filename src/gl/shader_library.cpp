#include "gl/shader_library.hpp"

#include "gl/embedded_shaders.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

namespace shadowfit::gl {
namespace {

const char* stageName(GLenum type) {
  switch (type) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_COMPUTE_SHADER: return "compute";
    case GL_GEOMETRY_SHADER: return "geometry";
    default: return "shader";
  }
}

bool parseInclude(const std::string& line, std::string& target) {
  static const std::regex includeLine(R"re(^\s*#\s*include\s+"([^"]+)"\s*$)re");
  std::smatch match;
  if (!std::regex_match(line, match, includeLine)) return false;
  target = match[1];
  return true;
}

struct Expander {
  // The file's text, or nullptr: an include left as written.
  std::function<const std::string*(std::string_view)> lookup;
  PreprocessedShader out;
  std::set<std::string, std::less<>> included;

  void expand(const std::string& path, int fileId, bool isRoot, std::string_view defines) {
    std::istringstream in(*lookup(path));
    std::string line;
    int lineNumber = 0;
    bool versionSeen = false;
    while (std::getline(in, line)) {
      ++lineNumber;
      if (isRoot && !versionSeen && line.rfind("#version", 0) == 0) {
        versionSeen = true;
        out.text += line + "\n";
        out.text += defines;
        if (!defines.empty() && defines.back() != '\n') out.text += "\n";
        out.text += "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(fileId) + "\n";
        continue;
      }
      std::string target;
      if (parseInclude(line, target)) {
        if (!included.contains(target) && lookup(target) == nullptr) {
          out.text += line + "\n";  // the engine's to resolve
          continue;
        }
        if (included.insert(target).second) {
          const int childId = static_cast<int>(out.files.size());
          out.files.push_back(target);
          out.text += "#line 1 " + std::to_string(childId) + "\n";
          expand(target, childId, false, {});
        }
        out.text += "#line " + std::to_string(lineNumber + 1) + " " + std::to_string(fileId) + "\n";
        continue;
      }
      out.text += line + "\n";
    }
    if (isRoot && !versionSeen) throw ShaderError(path + ": the first line must be a #version directive");
  }
};

// With SHADOWFIT_DUMP_SHADERS=DIR every stage the driver compiled is also written there, preprocessed, as
// FILE-<hash>.<stage> (the same text and defines once), for scripts/check_glsl.sh to run through the
// Khronos reference compiler: Mesa accepts things other drivers reject.
void dumpStage(const ShaderStage& stage, const std::string& text) {
  const char* dir = std::getenv("SHADOWFIT_DUMP_SHADERS");
  if (dir == nullptr || *dir == '\0') return;
  // e.g. shadowfit_reduce-0123456789abcdef.comp: the file it came from, a hash of the text.
  std::string stem = stage.path, extension = ".glsl";
  if (const std::size_t dot = stem.rfind('.'); dot != std::string::npos) {
    extension = stem.substr(dot);
    stem.resize(dot);
  }
  std::replace(stem.begin(), stem.end(), '/', '_');
  char hash[20];
  std::snprintf(hash, sizeof(hash), "-%016zx", std::hash<std::string>{}(text));
  const std::filesystem::path path = std::filesystem::path(dir) / (stem + hash + extension);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (std::filesystem::exists(path, error)) return;
  const std::filesystem::path temporary = path.string() + ".tmp" + std::to_string(getpid());
  std::ofstream(temporary) << text;
  std::filesystem::rename(temporary, path, error);  // atomic: test processes run side by side
}

Shader compileStage(const ShaderLibrary& library, const ShaderStage& stage, std::string_view defines) {
  const PreprocessedShader pre = library.preprocess(stage.path, defines);
  Shader shader(glCreateShader(stage.type));
  const char* text = pre.text.c_str();
  glShaderSource(shader.id(), 1, &text, nullptr);
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetShaderiv(shader.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
    glGetShaderInfoLog(shader.id(), length, nullptr, log.data());
    throw ShaderError("cannot compile " + std::string(stageName(stage.type)) + " shader " + stage.path +
                      ":\n" + ShaderLibrary::translateLog(log.c_str(), pre.files));
  }
  dumpStage(stage, pre.text);
  return shader;
}

}  // namespace

ShaderLibrary::ShaderLibrary() : ShaderLibrary({coreShaders()}) {}

ShaderLibrary::ShaderLibrary(std::initializer_list<std::span<const EmbeddedShader>> tables) {
  for (std::span<const EmbeddedShader> table : tables)
    for (const EmbeddedShader& shader : table) sources_.emplace(shader.path, shader.source);
}

ShaderLibrary::ShaderLibrary(std::map<std::string, std::string, std::less<>> sources)
    : sources_(std::move(sources)) {}

const std::string& ShaderLibrary::source(std::string_view path) const {
  auto it = sources_.find(path);
  if (it == sources_.end()) throw ShaderError("no shader file named " + std::string(path));
  return it->second;
}

PreprocessedShader ShaderLibrary::preprocess(std::string_view path, std::string_view defines, const ForeignInclude& foreign) const {
  std::map<std::string, std::optional<std::string>, std::less<>> resolved;  // each foreign file asked once
  auto lookup = [&](std::string_view p) -> const std::string* {
    if (!foreign || sources_.contains(p)) return &source(p);
    auto it = resolved.find(p);
    if (it == resolved.end()) it = resolved.emplace(std::string(p), foreign(p)).first;
    return it->second ? &*it->second : nullptr;
  };
  Expander expander{lookup, {}, {}};
  expander.out.files.emplace_back(path);
  expander.included.emplace(path);
  expander.expand(std::string(path), 0, true, defines);
  return std::move(expander.out);
}

Program ShaderLibrary::build(std::initializer_list<ShaderStage> stages, std::string_view defines) const {
  std::vector<Shader> shaders;
  std::string names;
  for (const ShaderStage& stage : stages) {
    shaders.push_back(compileStage(*this, stage, defines));
    names += (names.empty() ? "" : " + ") + stage.path;
  }
  Program program(glCreateProgram());
  for (const Shader& shader : shaders) glAttachShader(program.id(), shader.id());
  glLinkProgram(program.id());
  for (const Shader& shader : shaders) glDetachShader(program.id(), shader.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    GLint length = 0;
    glGetProgramiv(program.id(), GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<size_t>(length > 0 ? length : 1), '\0');
    glGetProgramInfoLog(program.id(), length, nullptr, log.data());
    throw ShaderError("cannot link program " + names + ":\n" + log.c_str());
  }
  return program;
}

std::string ShaderLibrary::translateLog(std::string_view log, const std::vector<std::string>& files) {
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\))");
  static const std::regex nvidia(R"(^(\d+)\((\d+)\))");
  static const std::regex amd(R"(^(ERROR|WARNING): (\d+):(\d+):)");
  auto fileName = [&](const std::string& index) -> std::string {
    const size_t i = std::stoul(index);
    return i < files.size() ? files[i] : "source " + index;
  };
  std::istringstream in{std::string(log)};
  std::string line, out;
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_search(line, m, mesa)) {
      line = fileName(m[1]) + ":" + m[2].str() + "(" + m[3].str() + ")" + m.suffix().str();
    } else if (std::regex_search(line, m, nvidia)) {
      line = fileName(m[1]) + ":" + m[2].str() + m.suffix().str();
    } else if (std::regex_search(line, m, amd)) {
      line = m[1].str() + ": " + fileName(m[2]) + ":" + m[3].str() + ":" + m.suffix().str();
    }
    if (!line.empty()) out += line + "\n";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

}  // namespace shadowfit::gl
