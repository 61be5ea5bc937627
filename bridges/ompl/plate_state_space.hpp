#pragma once
/// fprm's configuration space as an OMPL state space (docs/ompl.md): the compound space
/// grasp (x1, x3, theta) x translation x rotation, whose states also carry the equilibrium shape
/// of the plate there, because several equilibria can share one grasp.

#include <ompl/base/StateSpace.h>
#include <atomic>
#include <cstdint>

#include "fprm/planning/configuration.hpp"
#include "fprm/planning/configuration_metric.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm::ompl_bridge {

/// Components: "grasp" (RealVectorStateSpace(3): x1 [m], x3 [m], theta [rad]), "translation"
/// (RealVectorStateSpace(3) bounded by the workspace) and "rotation" (SO3StateSpace). Distances
/// are ConfigurationMetric's; interpolation moves the pose along interpolate(Pose) and the grasp
/// along the straight segment, and solves the shape warm-started from the `from` state's (the
/// branch the plate is on when it moves there quasi-statically). Const methods are thread-safe
/// if the solver is.
class PlateStateSpace : public ompl::base::CompoundStateSpace {
 public:
  enum Component : unsigned { kGrasp = 0, kTranslation = 1, kRotation = 2 };

  /// A state: the compound (grasp, translation, rotation) plus its equilibrium.
  class StateType : public ompl::base::CompoundStateSpace::StateType {
   public:
    ControlPoints shape;      ///< 2 x (n+1) control points in the plate frame; empty if unsolved
    bool admissible = false;  ///< `shape` is an admissible equilibrium of the grasp (ShapeSolver)
  };

  /// `plate` and `solver` must outlive the space. `grasps` bounds the grasp component,
  /// `workspace` the translation.
  PlateStateSpace(const Plate& plate, const ShapeSolver& solver, const GraspBounds& grasps,
                  const Eigen::AlignedBox3d& workspace);

  /// The configuration `state` stands for, shape included.
  Configuration configuration(const ompl::base::State* state) const;
  /// Sets every component of `state` and its shape from `c`.
  void set_configuration(ompl::base::State* state, const Configuration& c, bool admissible) const;
  /// Solves the shape of `state`'s grasp warm-started from `from` (cold if `from` has none) and
  /// stores it with its admissibility.
  void solve_shape(ompl::base::State* state, const Configuration* from) const;

  double distance(const ompl::base::State* a, const ompl::base::State* b) const override;
  /// The metric's distance across the bounds: sqrt(|workspace diagonal|^2 + (pi L)^2 + grasp box
  /// diagonal^2 with theta scaled by L).
  double getMaximumExtent() const override;
  bool equalStates(const ompl::base::State* a, const ompl::base::State* b) const override;
  void copyState(ompl::base::State* destination, const ompl::base::State* source) const override;
  void interpolate(const ompl::base::State* from, const ompl::base::State* to, double t,
                   ompl::base::State* state) const override;
  ompl::base::State* allocState() const override;
  /// EquilibriumStateSampler.
  ompl::base::StateSamplerPtr allocDefaultStateSampler() const override;
  /// Default projection (KPIECE and other projection-based planners): the translation.
  void registerProjections() override;
  void printState(const ompl::base::State* state, std::ostream& out) const override;

  /// Samplers allocated from now on draw from streams keyed by (seed, allocation index), so a
  /// run's samples do not depend on OMPL's process-wide seed (set once per process).
  void set_sampler_seed(std::uint64_t seed) { sampler_seed_ = seed; }
  /// The local seed of the next sampler allocated.
  std::uint64_t next_sampler_seed() const;

  const Plate& plate() const { return plate_; }
  const ShapeSolver& solver() const { return solver_; }
  const ConfigurationMetric& metric() const { return metric_; }
  const GraspBounds& grasp_bounds() const { return grasps_; }
  const Eigen::AlignedBox3d& workspace() const { return workspace_; }

 private:
  const Plate& plate_;
  const ShapeSolver& solver_;
  ConfigurationMetric metric_;
  GraspBounds grasps_;
  Eigen::AlignedBox3d workspace_;
  std::uint64_t sampler_seed_ = 1;
  mutable std::atomic<std::uint64_t> samplers_{0};
};

}  // namespace fprm::ompl_bridge
