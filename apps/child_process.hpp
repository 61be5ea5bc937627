#pragma once
// Runs another program (fprm itself, for fprm bench) with its output in files and a hard time
// limit, so that a run that crashes or hangs costs only itself.

#include <atomic>
#include <string>
#include <vector>

namespace fprm::cli {

struct ChildResult {
  int exit_code = -1;        ///< the program's exit status; -1 if it did not exit normally
  int signal = 0;            ///< the signal that ended it, if any
  bool killed = false;       ///< it overran `limit` and was killed (signal is then SIGKILL)
  bool cancelled = false;    ///< `cancel` was set while it ran, and it was stopped
  double seconds = 0.0;      ///< wall time
  double cpu_seconds = 0.0;  ///< user + system time of the program (and its waited-for children)
};

/// Runs `argv` (argv[0] a path) with stdout to `out_file`, stderr to `err_file` and stdin from
/// /dev/null; kills it after `limit` seconds. Once `cancel` (if given) is set, sends it SIGTERM
/// and, if it has not ended kCancelGrace seconds later, SIGKILL. Throws std::runtime_error if it
/// cannot be started.
ChildResult run_child(const std::vector<std::string>& argv, const std::string& out_file,
                      const std::string& err_file, double limit,
                      const std::atomic<bool>* cancel = nullptr);

/// Seconds a cancelled child gets to stop by itself (fprm plan stops within a fraction of one).
inline constexpr double kCancelGrace = 0.5;

/// The path of the running executable (/proc/self/exe).
std::string own_executable();

}  // namespace fprm::cli
