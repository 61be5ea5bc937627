#pragma once
/// The sampler of f-PRM's step 1 (paper section 3.1; docs/planner.md, step 2): random grasps,
/// each solved cold, and random poses of the admissible ones, checked by the validator.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fprm/planning/configuration.hpp"
#include "fprm/planning/configuration_validator.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm {

/// Draws grasp i from the seed's grasp-sample stream i (random_streams.hpp), so a sample does not
/// depend on threads or on the samples before it. Thread-safe.
class GraspPoseSampler {
 public:
  /// The solver, validator and options must outlive the sampler.
  GraspPoseSampler(const ShapeSolver& solver, const ConfigurationValidator& validator,
                   const PlannerOptions& options)
      : solver_(solver), validator_(validator), options_(options) {}

  struct Samples {
    /// The valid configurations, grasp by grasp in stream order, each grasp's in pose order.
    std::vector<Configuration> configurations;
    std::size_t admissible = 0;  ///< grasps whose equilibrium is admissible
  };
  /// Grasps `first` ... `first + count - 1`, each with options.poses_per_grasp uniform poses in
  /// the workspace. The rigid baseline keeps `start`'s grasp and shape and samples poses only.
  Samples sample(std::uint64_t first, std::size_t count, const Configuration& start) const;

 private:
  const ShapeSolver& solver_;
  const ConfigurationValidator& validator_;
  const PlannerOptions& options_;
};

}  // namespace fprm
