#include "fprm/api/thread_limit.hpp"

#include "fprm/api/value_checks.hpp"

namespace fprm {

int checked_threads(int requested) {
  require_count("threads", requested, 0, kMaxThreads);
  return requested > 0 ? requested
                       : static_cast<int>(tbb::global_control::active_value(
                             tbb::global_control::max_allowed_parallelism));
}

ThreadLimit::ThreadLimit(int requested)
    : threads_(checked_threads(requested)),
      control_(tbb::global_control::max_allowed_parallelism, threads_) {}

}  // namespace fprm
