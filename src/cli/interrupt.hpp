// Ctrl-C (SIGINT) and SIGTERM as a request to stop between frames, so a long run can write what
// it measured so far. While an InterruptScope lives, the first signal sets interrupted(); the
// handler then reverts to the default, so a second one ends the process at once. Scopes nest: an
// inner one (a suite's view inside the suite's) keeps the outer one's request, so a signal that
// lands between two views still stops the suite.
#pragma once

namespace shadowfit::cli {

class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;
};

bool interrupted();

// The conventional exit status of a run stopped by SIGINT (128 + 2).
inline constexpr int kExitInterrupted = 130;

}  // namespace shadowfit::cli
