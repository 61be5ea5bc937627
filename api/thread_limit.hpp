#pragma once
// The number of threads a facade call runs on (internal header of the facade, not installed).

#include <tbb/global_control.h>

namespace fprm {

/// More threads than any machine fprm runs on has cores; each thread costs a stack.
inline constexpr int kMaxThreads = 1024;

/// `requested`, or for 0 as many threads as the caller allows now (all cores unless an enclosing
/// limit says fewer). Throws InputError naming `threads` outside 0..kMaxThreads.
int checked_threads(int requested);

/// Bounds TBB's parallelism to checked_threads(requested) for as long as it lives. The results of
/// every call it bounds are the same whatever the count.
class ThreadLimit {
 public:
  explicit ThreadLimit(int requested);
  int threads() const { return threads_; }

 private:
  int threads_;
  tbb::global_control control_;
};

}  // namespace fprm
