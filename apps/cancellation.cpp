#include "apps/cancellation.hpp"

#include <unistd.h>

#include <csignal>

#include "apps/exit_codes.hpp"
#include "fprm/io/atomic_file.hpp"

namespace fprm::cli {

namespace {

// What the handler touches: lock-free atomics only (async-signal-safe).
std::atomic<bool> g_cancelled{false};
std::atomic<int> g_signal{0};
std::atomic<bool> g_immediate{false};

int code_for(int number) {
  return number == SIGINT ? exit_code::cancelled_by_sigint : exit_code::cancelled_by_sigterm;
}

extern "C" void on_signal(int number) {
  if (g_immediate.load() || g_cancelled.load()) {
    remove_unfinished_temporary();
    ::_exit(code_for(number));
  }
  g_signal.store(number);
  g_cancelled.store(true);
}

}  // namespace

Cancellation::Cancellation(Mode mode) {
  g_immediate.store(mode == Mode::immediate);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  for (int number : {SIGINT, SIGTERM}) ::sigaction(number, &action, nullptr);
}

Cancellation::~Cancellation() {
  for (int number : {SIGINT, SIGTERM}) std::signal(number, SIG_DFL);
}

const std::atomic<bool>& Cancellation::flag() const { return g_cancelled; }

int Cancellation::exit_code() const {
  const int number = g_signal.load();
  return number == 0 ? exit_code::ok : code_for(number);
}

}  // namespace fprm::cli
