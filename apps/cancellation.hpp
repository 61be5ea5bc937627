#pragma once
// Ctrl-C (SIGINT) and SIGTERM for the long commands (docs/commands.md, "Cancellation"). While a
// Cancellation lives, the first signal sets cancelled() — commands that can stop cleanly (plan)
// poll it — or, in immediate mode, ends the process at once; a second signal always ends it at
// once. Ending at once removes the temporary of an atomic write in progress, so that no partial
// output is ever left, and exits with 128 + the signal number (130 for SIGINT, 143 for SIGTERM).

#include <atomic>

namespace fprm::cli {

class Cancellation {
 public:
  enum class Mode { cooperative, immediate };
  explicit Cancellation(Mode mode);
  ~Cancellation();  ///< restores the default handlers
  Cancellation(const Cancellation&) = delete;
  Cancellation& operator=(const Cancellation&) = delete;

  /// Set by the first signal in cooperative mode.
  const std::atomic<bool>& flag() const;
  bool cancelled() const { return flag().load(); }
  /// The exit code for the signal received (exit_codes.hpp: 130 SIGINT, 143 SIGTERM); 0 if none.
  int exit_code() const;
};

}  // namespace fprm::cli
