// Shader files: includes, #line bookkeeping, and errors that name the file and line.
#include "gl/shader_library.hpp"
#include "render/testbed_shaders.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

namespace shadowfit::gl {
namespace {

ShaderLibrary libraryWithBrokenInclude() {
  return ShaderLibrary({
      {"main.frag", "#version 450 core\n#include \"common/a.glsl\"\nout vec4 color;\nvoid main() { color = a(); }\n"},
      {"common/a.glsl", "#include \"common/b.glsl\"\nvec4 a() {\n  return b() + undefined_thing;\n}\n"},
      {"common/b.glsl", "vec4 b() { return vec4(1.0); }\n"},
  });
}

TEST(ShaderLibrary, ExpandsIncludesOnceWithLineDirectives) {
  ShaderLibrary library({
      {"root.vert", "#version 450 core\n#include \"x.glsl\"\n#include \"x.glsl\"\nvoid main() {}\n"},
      {"x.glsl", "float x() { return 1.0; }\n"},
  });
  const PreprocessedShader pre = library.preprocess("root.vert", "#define FOO 1\n");
  EXPECT_EQ(pre.text.rfind("#version 450 core\n#define FOO 1\n", 0), 0u) << pre.text;
  EXPECT_EQ(pre.text.find("float x()"), pre.text.rfind("float x()")) << "included twice:\n" << pre.text;
  ASSERT_EQ(pre.files.size(), 2u);
  EXPECT_EQ(pre.files[0], "root.vert");
  EXPECT_EQ(pre.files[1], "x.glsl");
  EXPECT_NE(pre.text.find("#line 1 1\nfloat x()"), std::string::npos) << pre.text;
  EXPECT_NE(pre.text.find("#line 4 0\nvoid main()"), std::string::npos) << pre.text;
}

TEST(ShaderLibrary, CompileErrorNamesIncludedFileAndLine) {
  test::glContext();
  try {
    libraryWithBrokenInclude().build({{GL_FRAGMENT_SHADER, "main.frag"}});
    FAIL() << "a shader with an undefined identifier compiled";
  } catch (const ShaderError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("main.frag"), std::string::npos) << message;
    EXPECT_NE(message.find("common/a.glsl:3"), std::string::npos) << message;
  }
}

TEST(ShaderLibrary, MissingFileAndMissingVersionAreErrors) {
  ShaderLibrary library({{"a.vert", "#version 450 core\n#include \"nope.glsl\"\n"}, {"b.vert", "void main() {}\n"}});
  EXPECT_THROW(library.preprocess("a.vert"), ShaderError);
  EXPECT_THROW(library.preprocess("b.vert"), ShaderError);
  EXPECT_THROW(library.preprocess("c.vert"), ShaderError);
}

TEST(ShaderLibrary, TranslatesDriverLogFormats) {
  const std::vector<std::string> files = {"main.frag", "common/a.glsl"};
  EXPECT_EQ(ShaderLibrary::translateLog("1:3(12): error: bad", files), "common/a.glsl:3(12): error: bad");
  EXPECT_EQ(ShaderLibrary::translateLog("1(3) : error C1008: bad", files), "common/a.glsl:3 : error C1008: bad");
  EXPECT_EQ(ShaderLibrary::translateLog("ERROR: 0:7: bad", files), "ERROR: main.frag:7: bad");
}

TEST(ShaderLibrary, EveryEmbeddedProgramBuilds) {
  test::glContext();
  const ShaderLibrary library = testbedShaderLibrary();
  for (const char* defines : {"", "#define SKINNED 1\n"}) {
    EXPECT_NO_THROW(library.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "shading.frag"}}, defines));
    EXPECT_NO_THROW(library.build({{GL_VERTEX_SHADER, "mesh.vert"}, {GL_FRAGMENT_SHADER, "depth_only.frag"}}, defines));
  }
  EXPECT_NO_THROW(library.build({{GL_VERTEX_SHADER, "fullscreen.vert"}, {GL_FRAGMENT_SHADER, "shadow_inset.frag"}}));
}

}  // namespace
}  // namespace shadowfit::gl
