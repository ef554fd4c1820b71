#include "shadow/engine_source.hpp"

#include "gl/embedded_shaders.hpp"
#include "gl/shader_library.hpp"

#include <map>
#include <stdexcept>

namespace shadowfit {

std::string preprocessEngineSource(std::string_view source, std::string_view defines, const EngineIncludeResolver& engineIncludes,
                                   const char* who) {
  constexpr std::string_view kRoot = "(engine source)";
  std::map<std::string, std::string, std::less<>> files;
  for (const gl::EmbeddedShader& shader : gl::coreShaders()) files.emplace(shader.path, shader.source);
  files.emplace(kRoot, source);
  // The library's names are its own: one it does not have is a mistake, never the engine's file.
  auto foreign = [&engineIncludes](std::string_view name) -> std::optional<std::string> {
    if (name.starts_with("shadowfit/")) throw gl::ShaderError(std::string("no shadowfit GLSL file named ").append(name));
    return engineIncludes ? engineIncludes(name) : std::nullopt;
  };
  try {
    return gl::ShaderLibrary(std::move(files)).preprocess(kRoot, defines, foreign).text;
  } catch (const gl::ShaderError& e) {
    throw std::invalid_argument(std::string(who).append(": ").append(e.what()));
  }
}

}  // namespace shadowfit
