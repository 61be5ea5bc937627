#pragma once
/// The planner's view of the scene: is a configuration whose shape is known valid (free of
/// collision, keeping the clearance, translation inside the workspace)? An abstract interface in
/// the manner of OMPL's StateValidityChecker; the planner never knows which backend answers.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "planning/configuration.hpp"

namespace fprm {

/// Validity of plate configurations. Implementations must be deterministic and safe for
/// concurrent calls. Every configuration checked is counted.
class ConfigurationValidator {
 public:
  virtual ~ConfigurationValidator() = default;

  bool is_valid(const Configuration& configuration) const;

  /// Fast path for rigid motions and pose sampling: one shape at many poses, so that shape work
  /// (meshing) is done once. Number of leading poses that are valid (checking stops at the first
  /// invalid one); poses.size() when all are.
  std::size_t valid_prefix(const ControlPoints& shape, std::span<const Pose> poses) const;

  /// Validity of each of `poses` with the plate in `shape`.
  std::vector<bool> valid_poses(const ControlPoints& shape, std::span<const Pose> poses) const;

  /// Why an invalid configuration is invalid, in words for an error message ("in collision",
  /// "outside the workspace", ...). Not counted.
  virtual std::string explain(const Configuration& configuration) const = 0;

  /// Number of configurations checked so far (thread-safe).
  std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }

 protected:
  /// Sets valid[i] for poses checked in order, and returns how many were checked: all of them, or
  /// when `stop_at_invalid`, up to and including the first invalid one. `valid` has poses.size()
  /// entries, all false on entry.
  virtual std::size_t check(const ControlPoints& shape, std::span<const Pose> poses,
                            bool stop_at_invalid, std::vector<bool>& valid) const = 0;

 private:
  mutable std::atomic<std::uint64_t> checks_{0};
};

}  // namespace fprm
