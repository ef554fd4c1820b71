// The library's log: one line per message on stderr. Warnings always show; info and debug lines
// show when SHADOWFIT_LOG is "info" or "debug" (Debug builds default to "debug"); "error" (or
// setThreshold, the command line's --quiet) leaves only errors.
#pragma once

#include <string_view>

namespace shadowfit::log {

enum class Level { Debug, Info, Warn, Error };

bool enabled(Level level);
// Overrides SHADOWFIT_LOG from here on (the command line's --quiet: Error).
void setThreshold(Level level);
void write(Level level, std::string_view message);

inline void debug(std::string_view m) { write(Level::Debug, m); }
inline void info(std::string_view m) { write(Level::Info, m); }
inline void warn(std::string_view m) { write(Level::Warn, m); }

}  // namespace shadowfit::log
