// Writing a whole file so that readers see the old file or the complete new one, never a torn
// one: the bytes go to a temporary file in the same folder, which is written and closed (each
// checked: a full disk fails here, not silently) and renamed over the target. No fsync: this
// guards against failed writes, not against power loss.
#pragma once

#include "util/io_error.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

namespace shadowfit {

// An IoError (util/io_error.hpp): callers let it through as any other failed write.
class FileWriteError : public IoError {
 public:
  using IoError::IoError;
};

// Why `path` cannot be written as a file, before trying: it is a folder, not a regular file (a
// device, a FIFO: never renamed over), or its folder is missing; empty when none of these.
std::string unwritableTarget(const std::string& path);

// Throws FileWriteError, one line naming `path` and the cause, when the target is a folder or
// not a regular file (a device, a FIFO), its folder is missing or read-only, or a write fails;
// the temporary file is removed then.
void writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace shadowfit
