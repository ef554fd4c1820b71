// The headless context: OpenGL 4.5 core through EGL, and a clear error when none can be had.
#include "test_support.hpp"

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cstdlib>

namespace shadowfit {
namespace {

TEST(HeadlessContext, ReportsOpenGL45Core) {
  const ContextInfo& info = test::glContext().info();
  EXPECT_GE(info.major * 10 + info.minor, 45) << info.version;
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_TRUE(info.eglPlatform == "device" || info.eglPlatform == "surfaceless") << info.eglPlatform;
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(HeadlessContext, ForcedSurfacelessPlatformWorks) {
  setenv("SHADOWFIT_EGL_PLATFORM", "surfaceless", 1);
  HeadlessContext context(false);
  unsetenv("SHADOWFIT_EGL_PLATFORM");
  EXPECT_EQ(context.info().eglPlatform, "surfaceless");
}

TEST(HeadlessContext, AnUnknownForcedPlatformGivesOneLineErrorNamingIt) {
  setenv("SHADOWFIT_EGL_PLATFORM", "none", 1);
  try {
    HeadlessContext context(false);
    unsetenv("SHADOWFIT_EGL_PLATFORM");
    FAIL() << "a context was made with no platform allowed";
  } catch (const ContextError& e) {
    unsetenv("SHADOWFIT_EGL_PLATFORM");
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find("SHADOWFIT_EGL_PLATFORM=none is not a platform"), std::string::npos) << message;
  }
}


}  // namespace
}  // namespace shadowfit
