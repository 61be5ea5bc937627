#pragma once
// Runs the fprm executable and signals it once it is at work: after it has installed its
// SIGINT and SIGTERM handlers (its /proc status says it catches both), after `ready` holds, and
// after `delay` more, so that the signal lands in the middle of the work rather than before it.

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace fprm::test {

/// True if process `pid` has handlers for both SIGINT and SIGTERM (the SigCgt mask of
/// /proc/PID/status: bit N-1 for signal N).
inline bool catches_interrupts(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("SigCgt:", 0) != 0) continue;
    const unsigned long long mask = std::stoull(line.substr(7), nullptr, 16);
    return (mask >> (SIGINT - 1) & 1) && (mask >> (SIGTERM - 1) & 1);
  }
  return false;
}

struct Interrupted {
  int exit_code = -1;      ///< -1 if it did not exit normally
  bool signalled = false;  ///< false: it ended before it was ready for the signal
};

/// Starts fprm with `arguments`, waits until it catches SIGINT and SIGTERM and `ready()` is
/// true, then `delay`, sends `signal_number` and waits for it to end.
inline Interrupted interrupted_fprm(
    const std::vector<std::string>& arguments, std::chrono::milliseconds delay, int signal_number,
    const std::function<bool()>& ready = [] { return true; }) {
  std::vector<std::string> words = {FPRM_EXECUTABLE};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  Interrupted result;
  pid_t pid = 0;
  if (::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return result;
  int status = 0;
  const auto ended = [&] { return ::waitpid(pid, &status, WNOHANG) == pid; };
  bool done = false;
  while (!done && !(catches_interrupts(pid) && ready())) {
    done = ended();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!done) {
    std::this_thread::sleep_for(delay);
    result.signalled = true;
    ::kill(pid, signal_number);
    ::waitpid(pid, &status, 0);
  }
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace fprm::test
