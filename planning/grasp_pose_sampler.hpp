#pragma once
/// The sampler of f-PRM's step 1 (paper section 3.1; docs/planner.md, step 2): random grasps,
/// each solved cold (or wrench samples of the elastica, each solved warm from its shape), and
/// random poses of the admissible ones, checked by the validator.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/wrench_sampler.hpp"
#include "fprm/planning/configuration.hpp"
#include "fprm/planning/configuration_validator.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm {

/// Draws grasp i from the seed's grasp-sample stream i (random_streams.hpp) — with
/// options.sampler == GraspSampling::wrench, from the wrench samples i K .. i K + K - 1 of the
/// seed (K = planner_tuning::kWrenchDrawsPerGrasp), the first kept one — and its poses from
/// stream i, so a sample does not depend on threads or on the samples before it. Thread-safe.
class GraspPoseSampler {
 public:
  /// The solver, validator and options must outlive the sampler; `plate` is the one `solver`
  /// solves (its elastica is what wrench sampling draws from; InputError if it is not valid).
  GraspPoseSampler(const Plate& plate, const ShapeSolver& solver,
                   const ConfigurationValidator& validator, const PlannerOptions& options);
  ~GraspPoseSampler();

  struct Samples {
    /// The valid configurations, grasp by grasp in stream order, each grasp's in pose order.
    std::vector<Configuration> configurations;
    std::size_t admissible = 0;  ///< grasps whose equilibrium is admissible
  };
  /// Grasps `first` ... `first + count - 1`, each with options.poses_per_grasp uniform poses in
  /// the workspace. The rigid baseline keeps `start`'s grasp and shape and samples poses only.
  Samples sample(std::uint64_t first, std::size_t count, const Configuration& start) const;

 private:
  // Sample `index`'s grasp, drawn with `engine` or from the wrench samples, and its
  // equilibrium (not admissible when no wrench draw is kept).
  ShapeResult solve_sample(std::uint64_t index, std::mt19937_64& engine, Grasp& grasp) const;

  const ShapeSolver& solver_;
  const ConfigurationValidator& validator_;
  const PlannerOptions& options_;
  // Wrench sampling only: the plate's elastica and the sampler drawing from it.
  std::unique_ptr<const ElasticaSolver> elastica_;
  std::unique_ptr<const WrenchSampler> wrench_;
};

}  // namespace fprm
