// Headless OpenGL 4.5 core context through EGL (see include/shadowfit/gl_context.hpp).
// libepoxy resolves both the EGL and the GL entry points; it aborts when it cannot open the EGL or
// GL library, so we look for those first and turn their absence into a ContextError.
#include "gl/gl_context.hpp"

#include "gl/gl_debug.hpp"
#include "util/log.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <dlfcn.h>
#include <sys/resource.h>

#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace shadowfit {
namespace {

constexpr const char* kInstallHint =
    "install Mesa's EGL and llvmpipe (apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri) or a "
    "GPU driver with EGL";

bool libraryLoadable(const char* name) {
  void* handle = dlopen(name, RTLD_LAZY | RTLD_LOCAL);
  if (handle == nullptr) return false;
  dlclose(handle);
  return true;
}

bool hasExtension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view all(list);
  size_t pos = 0;
  while ((pos = all.find(name, pos)) != std::string_view::npos) {
    const bool startOk = pos == 0 || all[pos - 1] == ' ';
    const size_t end = pos + name.size();
    const bool endOk = end == all.size() || all[end] == ' ';
    if (startOk && endOk) return true;
    pos = end;
  }
  return false;
}

std::string eglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return "EGL error " + std::to_string(error);
  }
}

// A hardware device from EGL_EXT_device_enumeration, skipping Mesa's software device; `why`
// says what was missing when there is none.
EGLDisplay openDeviceDisplay(const char* clientExtensions, std::string& why) {
  if (!hasExtension(clientExtensions, "EGL_EXT_device_enumeration") ||
      !hasExtension(clientExtensions, "EGL_EXT_platform_device")) {
    why = "this EGL cannot enumerate devices";
    return EGL_NO_DISPLAY;
  }
  EGLint count = 0;
  why = "EGL lists no GPU device, only Mesa's software one";
  if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return EGL_NO_DISPLAY;
  std::vector<EGLDeviceEXT> devices(static_cast<size_t>(count));
  if (!eglQueryDevicesEXT(count, devices.data(), &count)) return EGL_NO_DISPLAY;
  for (EGLint i = 0; i < count; ++i) {
    const char* deviceExtensions = eglQueryDeviceStringEXT(devices[static_cast<size_t>(i)], EGL_EXTENSIONS);
    if (hasExtension(deviceExtensions, "EGL_MESA_device_software")) continue;
    EGLDisplay display =
        eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<size_t>(i)], nullptr);
    if (display == EGL_NO_DISPLAY) continue;
    EGLint major = 0, minor = 0;
    if (eglInitialize(display, &major, &minor)) {
      log::debug("EGL device " + std::to_string(i) + " of " + std::to_string(count) + " selected");
      return display;
    }
    why = "a GPU device failed to initialise (" + eglErrorName(eglGetError()) + ")";
  }
  return EGL_NO_DISPLAY;
}

// Mesa's surfaceless platform (llvmpipe without a GPU); `why` says what failed when it is not there.
EGLDisplay openSurfacelessDisplay(const char* clientExtensions, std::string& why) {
  if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless")) {
    why = std::string("Mesa's surfaceless platform is missing; ") + kInstallHint;
    return EGL_NO_DISPLAY;
  }
  EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
    // Mesa is there but would not start: most often too little memory (a ulimit) or no driver.
    why = "Mesa's surfaceless platform is installed but failed to initialise (" + eglErrorName(eglGetError()) + ")";
    rlimit limit{};
    if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
      why += ": the address-space limit of " + std::to_string(limit.rlim_cur >> 20) +
             " MiB (ulimit -v) is likely too small for llvmpipe";
    else
      why += "; is its driver (libgl1-mesa-dri) installed?";
    return EGL_NO_DISPLAY;
  }
  return display;
}

}  // namespace

struct HeadlessContext::Impl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  EGLSurface surface = EGL_NO_SURFACE;
  ContextInfo info;

  ~Impl() {
    if (display == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
  }
};

bool HeadlessContext::debugByDefault() {
#ifdef SHADOWFIT_GL_DEBUG
  return true;
#else
  return false;
#endif
}

namespace {

// The EGL and GL libraries the loader needs, named when missing.
void requireGlLibraries() {
  if (!libraryLoadable("libEGL.so.1"))
    throw ContextError(std::string("no OpenGL context: libEGL.so.1 is missing; ") + kInstallHint);
  if (!libraryLoadable("libOpenGL.so.0") && !libraryLoadable("libGL.so.1"))
    throw ContextError(
        "no OpenGL context: neither libOpenGL.so.0 nor libGL.so.1 is present; install libopengl0 "
        "(or libgl1)");
}

// The EGL display: the device platform where a hardware device is enumerated, else Mesa's
// surfaceless one (SHADOWFIT_EGL_PLATFORM forces one); sets info.eglPlatform.
EGLDisplay openDisplay(ContextInfo& info) {
  // Mesa's loader warnings would add lines to our one-line errors, which name the cause
  // themselves; EGL_LOG_LEVEL set by the user wins.
  setenv("EGL_LOG_LEVEL", "fatal", 0);
  const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  // SHADOWFIT_EGL_PLATFORM=surfaceless|device forces one platform (e.g. llvmpipe on a GPU box).
  const char* forced = std::getenv("SHADOWFIT_EGL_PLATFORM");
  if (forced && std::strcmp(forced, "device") != 0 && std::strcmp(forced, "surfaceless") != 0)
    throw ContextError(std::string("no OpenGL context: SHADOWFIT_EGL_PLATFORM=") + forced +
                       " is not a platform: use device or surfaceless, or unset it");
  const bool allowDevice = forced == nullptr || std::strcmp(forced, "device") == 0;
  const bool allowSurfaceless = forced == nullptr || std::strcmp(forced, "surfaceless") == 0;
  std::string noDevice, noSurfaceless;
  EGLDisplay display = EGL_NO_DISPLAY;
  if (allowDevice && (display = openDeviceDisplay(clientExtensions, noDevice)) != EGL_NO_DISPLAY) {
    info.eglPlatform = "device";
  } else if (allowSurfaceless && (display = openSurfacelessDisplay(clientExtensions, noSurfaceless)) != EGL_NO_DISPLAY) {
    info.eglPlatform = "surfaceless";
  } else if (!allowSurfaceless) {
    throw ContextError("no OpenGL context: SHADOWFIT_EGL_PLATFORM=device, but " + noDevice +
                       "; unset it to use Mesa's llvmpipe");
  } else {
    throw ContextError("no OpenGL context: " + noSurfaceless);
  }
  return display;
}

// A pbuffer-capable OpenGL config, any OpenGL config, or none where the driver takes none.
EGLConfig chooseConfig(EGLDisplay display, const char* displayExtensions, const std::string& eglVendor) {
  EGLConfig config = nullptr;
  EGLint configCount = 0;
  const EGLint pbufferConfig[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  const EGLint anyConfig[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  if (!eglChooseConfig(display, pbufferConfig, &config, 1, &configCount) || configCount == 0) {
    if (!eglChooseConfig(display, anyConfig, &config, 1, &configCount) || configCount == 0) {
      if (!hasExtension(displayExtensions, "EGL_KHR_no_config_context"))
        throw ContextError("no OpenGL context: the EGL driver (" + eglVendor +
                           ") has no OpenGL config; " + kInstallHint);
      config = EGL_NO_CONFIG_KHR;
    }
  }
  return config;
}

}  // namespace

HeadlessContext::HeadlessContext(bool debug) : impl_(std::make_unique<Impl>()) {
  requireGlLibraries();
  Impl& s = *impl_;
  s.display = openDisplay(s.info);
  const char* eglVendor = eglQueryString(s.display, EGL_VENDOR);
  s.info.eglVendor = eglVendor ? eglVendor : "";

  if (!eglBindAPI(EGL_OPENGL_API))
    throw ContextError("no OpenGL context: the EGL driver (" + s.info.eglVendor +
                       ") does not offer desktop OpenGL; " + kInstallHint);

  const char* displayExtensions = eglQueryString(s.display, EGL_EXTENSIONS);
  const bool surfaceless = hasExtension(displayExtensions, "EGL_KHR_surfaceless_context");
  const EGLConfig config = chooseConfig(s.display, displayExtensions, s.info.eglVendor);

  const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                                      EGL_CONTEXT_MINOR_VERSION, 5,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE,
                                      EGL_NONE};
  s.context = eglCreateContext(s.display, config, EGL_NO_CONTEXT, contextAttributes);
  if (s.context == EGL_NO_CONTEXT)
    throw ContextError("no OpenGL context: the EGL driver (" + s.info.eglVendor +
                       ") refused an OpenGL 4.5 core context (" + eglErrorName(eglGetError()) +
                       "); " + kInstallHint);

  if (!surfaceless) {
    const EGLint pbufferAttributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    s.surface = eglCreatePbufferSurface(s.display, config, pbufferAttributes);
  }
  if (!eglMakeCurrent(s.display, s.surface, s.surface, s.context))
    throw ContextError("no OpenGL context: eglMakeCurrent failed (" + eglErrorName(eglGetError()) + ")");

  auto glString = [](GLenum name) {
    const GLubyte* value = glGetString(name);
    return value ? std::string(reinterpret_cast<const char*>(value)) : std::string();
  };
  s.info.vendor = glString(GL_VENDOR);
  s.info.renderer = glString(GL_RENDERER);
  s.info.version = glString(GL_VERSION);
  glGetIntegerv(GL_MAJOR_VERSION, &s.info.major);
  glGetIntegerv(GL_MINOR_VERSION, &s.info.minor);
  if (s.info.major * 10 + s.info.minor < 45)
    throw ContextError("no OpenGL 4.5 context: " + s.info.renderer + " offers only OpenGL " +
                       s.info.version + "; " + kInstallHint);
  if (debug) gl::installDebugOutput();
}

HeadlessContext::~HeadlessContext() = default;

const ContextInfo& HeadlessContext::info() const { return impl_->info; }

}  // namespace shadowfit
