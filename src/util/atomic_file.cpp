#include "util/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace shadowfit {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw FileWriteError("cannot write " + path + ": " + why);
}

}  // namespace

std::string unwritableTarget(const std::string& path) {
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0) {
    if (S_ISDIR(target.st_mode)) return "it is a folder";
    if (!S_ISREG(target.st_mode)) return "not a regular file";
  }
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  std::error_code error;
  if (!folder.empty() && !std::filesystem::is_directory(folder, error)) return "no folder " + folder.string();
  return {};
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  if (const std::string problem = unwritableTarget(path); !problem.empty()) fail(path, problem);
  std::string temporary = path + ".tmp-XXXXXX";
  std::vector<char> name(temporary.begin(), temporary.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) fail(path, std::strerror(errno));
  temporary = name.data();
  auto abandon = [&](int code) {
    ::close(fd);
    ::unlink(temporary.c_str());
    fail(path, std::strerror(code));
  };
  for (std::size_t done = 0; done < bytes.size();) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) abandon(n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
  ::fchmod(fd, 0644);  // mkstemp makes it private; an output file is for everyone to read
  if (::close(fd) != 0) {
    const int code = errno;
    ::unlink(temporary.c_str());
    fail(path, std::strerror(code));
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int code = errno;
    ::unlink(temporary.c_str());
    fail(path, std::strerror(code));
  }
}

}  // namespace shadowfit
