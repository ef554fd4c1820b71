// `shadowfit info`: which OpenGL the testbed gets and how.
#include "cli/cli_common.hpp"
#include "cli/commands.hpp"

#include <shadowfit/gl_context.hpp>
#include <shadowfit/version.hpp>

#include <epoxy/gl.h>

#include <cstdio>

namespace shadowfit::cli {

CommandRunner addInfoCommand(CLI::App& app) {
  CLI::App* command = app.add_subcommand("info", "Print the OpenGL vendor, renderer, version and EGL platform");
  return [command]() {
    (void)command;
    HeadlessContext context;
    const ContextInfo& info = context.info();
    GLint maxTexture = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    std::printf("shadowfit %s\n", version());
    std::printf("EGL platform:     %s (%s)\n", info.eglPlatform.c_str(), info.eglVendor.c_str());
    std::printf("GL vendor:        %s\n", info.vendor.c_str());
    std::printf("GL renderer:      %s\n", info.renderer.c_str());
    std::printf("GL version:       %s\n", info.version.c_str());
    std::printf("max texture size: %d\n", maxTexture);
    GLint flags = 0;
    glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    std::printf("debug context:    %s\n", (flags & GL_CONTEXT_FLAG_DEBUG_BIT) ? "yes (KHR_debug messages logged)" : "no");
    return kExitOk;
  };
}

}  // namespace shadowfit::cli
