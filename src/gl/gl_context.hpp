// A headless OpenGL 4.5 core context through EGL: the EGL device platform when a hardware device
// is enumerated (NVIDIA's headless driver), Mesa's surfaceless platform otherwise (llvmpipe).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

namespace shadowfit {

// Thrown when no usable OpenGL 4.5 context can be made. what() is one line saying what is missing
// and what to install.
class ContextError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ContextInfo {
  std::string vendor;
  std::string renderer;
  std::string version;      // GL_VERSION
  std::string eglPlatform;  // "device" or "surfaceless"
  std::string eglVendor;
  int major = 0;
  int minor = 0;
};

class HeadlessContext {
 public:
  // Creates the context and makes it current on this thread. `debug` asks for a debug context
  // whose KHR_debug messages go to the log (on by default in Debug builds).
  explicit HeadlessContext(bool debug = debugByDefault());
  ~HeadlessContext();
  HeadlessContext(const HeadlessContext&) = delete;
  HeadlessContext& operator=(const HeadlessContext&) = delete;

  const ContextInfo& info() const;

  // True in Debug builds of the library.
  static bool debugByDefault();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace shadowfit
