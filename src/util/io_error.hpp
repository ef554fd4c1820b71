// A file the program cannot write (or encode for writing): one line naming the path and the cause.
// The command line prints it and exits 1.
#pragma once

#include <stdexcept>

namespace shadowfit {

class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace shadowfit
