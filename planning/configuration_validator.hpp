#pragma once
/// The planner's view of the scene: is a configuration whose shape is known valid (its solid
/// free of the obstacles by the clearance, translation inside the workspace), and by how much?
/// An abstract interface in the manner of OMPL's StateValidityChecker; the planner never knows
/// which backend answers.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "fprm/planning/configuration.hpp"

namespace fprm {

/// Validity of plate configurations, and their margins: the margin of a valid configuration is a
/// distance m >= 0 such that moving no point of the plate by more than m keeps it valid (1-
/// Lipschitz in the largest point motion, which is what the motion certificate of
/// docs/path-format.md needs). Implementations must be deterministic and safe for concurrent
/// calls. Every configuration checked is counted.
class ConfigurationValidator {
 public:
  /// The margin of an invalid configuration.
  static constexpr double kInvalid = -std::numeric_limits<double>::infinity();

  virtual ~ConfigurationValidator() = default;

  bool is_valid(const Configuration& configuration) const;

  /// Fast path for rigid motions and pose sampling: one shape at many poses, so that shape work
  /// (meshing) is done once. Number of leading poses that are valid (checking stops at the first
  /// invalid one); poses.size() when all are.
  std::size_t valid_prefix(const ControlPoints& shape, std::span<const Pose> poses) const;

  /// Validity of each of `poses` with the plate in `shape`.
  std::vector<bool> valid_poses(const ControlPoints& shape, std::span<const Pose> poses) const;

  /// min(margin, cap) of each pose with the plate in `shape`, kInvalid for invalid ones; with
  /// `stop_at_invalid` the poses after the first invalid one are not checked and get kInvalid.
  /// A larger cap costs more (the distance search prunes beyond it). cap > 0.
  std::vector<double> margins(const ControlPoints& shape, std::span<const Pose> poses, double cap,
                              bool stop_at_invalid = false) const;
  double margin(const Configuration& configuration, double cap) const;

  /// Why an invalid configuration is invalid, in words for an error message ("in collision",
  /// "outside the workspace", ...). Not counted.
  virtual std::string explain(const Configuration& configuration) const = 0;

  /// Number of configurations checked so far (thread-safe).
  std::uint64_t checks() const { return checks_.load(std::memory_order_relaxed); }

 protected:
  /// Sets margin[i] for poses checked in order, and returns how many were checked: all of them,
  /// or when `stop_at_invalid`, up to and including the first invalid one. `margin` has
  /// poses.size() entries, all kInvalid on entry. cap == 0 asks for validity only: a valid pose
  /// may then get 0 (cheaper early-exit tests); cap > 0 asks for min(margin, cap).
  virtual std::size_t evaluate(const ControlPoints& shape, std::span<const Pose> poses, double cap,
                               bool stop_at_invalid, std::vector<double>& margin) const = 0;

 private:
  std::size_t counted(const ControlPoints& shape, std::span<const Pose> poses, double cap,
                      bool stop_at_invalid, std::vector<double>& margin) const;

  mutable std::atomic<std::uint64_t> checks_{0};
};

}  // namespace fprm
