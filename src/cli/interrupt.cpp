#include "cli/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace shadowfit::cli {
namespace {

std::atomic<bool> requested{false};
struct sigaction previousInt {}, previousTerm {};
int depth = 0;  // scopes alive: the outermost installs and resets, an inner one (a suite's view) inherits

extern "C" void onStopSignal(int) { requested.store(true); }

}  // namespace

InterruptScope::InterruptScope() {
  if (depth++ > 0) return;
  requested.store(false);
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  action.sa_flags = SA_RESETHAND;  // the second signal gets the default action
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previousInt);
  sigaction(SIGTERM, &action, &previousTerm);
}

InterruptScope::~InterruptScope() {
  if (--depth > 0) return;
  sigaction(SIGINT, &previousInt, nullptr);
  sigaction(SIGTERM, &previousTerm, nullptr);
}

bool interrupted() { return requested.load(); }

}  // namespace shadowfit::cli
