#include "util/log.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace shadowfit::log {
namespace {

Level& threshold() {
  static Level level = [] {
    const char* env = std::getenv("SHADOWFIT_LOG");
    if (env != nullptr) {
      if (std::strcmp(env, "debug") == 0) return Level::Debug;
      if (std::strcmp(env, "info") == 0) return Level::Info;
      if (std::strcmp(env, "error") == 0) return Level::Error;
      return Level::Warn;
    }
#ifdef SHADOWFIT_GL_DEBUG
    return Level::Debug;
#else
    return Level::Warn;
#endif
  }();
  return level;
}

const char* prefix(Level level) {
  switch (level) {
    case Level::Debug: return "debug";
    case Level::Info: return "info";
    case Level::Warn: return "warning";
    case Level::Error: return "error";
  }
  return "";
}

}  // namespace

bool enabled(Level level) { return level >= threshold(); }

void setThreshold(Level level) { threshold() = level; }

void write(Level level, std::string_view message) {
  if (!enabled(level)) return;
  std::fprintf(stderr, "shadowfit: %s: %.*s\n", prefix(level), static_cast<int>(message.size()),
               message.data());
}

}  // namespace shadowfit::log
