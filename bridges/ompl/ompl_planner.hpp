#pragma once
/// Any OMPL geometric planner on an fprm scene (docs/ompl.md), behind an interface like
/// FlexiblePrm's and without OMPL headers, so that callers compile without OMPL.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fprm/planning/flexible_prm.hpp"
#include "fprm/planning/local_planner.hpp"
#include "fprm/planning/termination_condition.hpp"

namespace fprm::ompl_bridge {

/// OMPL planner parameters by OMPL's names and in its text form ("range", "0.05"), set through
/// the planner's ParamSet in this order; the planner's defaults for the others.
using PlannerParameters = std::vector<std::pair<std::string, std::string>>;

/// Empty if the OMPL planner `name` has every parameter of `parameters` and accepts its value;
/// else why not, naming the parameter (and, for an unknown one, those the planner has).
std::string planner_parameters_error(const std::string& name, const PlannerParameters& parameters);

/// Counters of the last solve(), for logs and benchmarks.
struct OmplPlannerStats {
  std::size_t graph_states = 0, graph_motions = 0;       ///< the planner's PlannerData
  std::uint64_t motions_checked = 0, motions_valid = 0;  ///< by the motion validator
  std::uint64_t equilibria = 0;        ///< ShapeSolver calls (sampling, interpolation, edges)
  std::uint64_t collision_checks = 0;  ///< configurations checked by the validator
  std::size_t solution_states = 0;     ///< of OMPL's solution path, before densifying
  /// Why motions were refused: "end state invalid", then each failing LocalPlanOutcome in words.
  std::vector<std::pair<std::string, std::uint64_t>> motion_failures;
  std::string ompl_status;  ///< OMPL's PlannerStatus in words ("Exact solution", ...)
};

/// Plans with the OMPL planner `name` (ompl_bridge::planner_names()) in the space of
/// make_space_information(), with OMPL's default planner settings but for `parameters`. The
/// referenced plate, solver
/// and validator must outlive it. Not thread-safe; OMPL's own random streams are seeded once per
/// process (ompl::RNG::setSeed, which the fprm command calls), the state samplers by
/// options.seed.
class OmplPlanner {
 public:
  /// Throws std::invalid_argument for an unknown planner name, bad options, or a parameter the
  /// planner does not have or refuses the value of (naming it, and the planner's parameters).
  OmplPlanner(const Plate& plate, const ShapeSolver& solver,
              const ConfigurationValidator& validator, const PlannerOptions& options,
              const std::string& name, PlannerParameters parameters = {});
  ~OmplPlanner();
  OmplPlanner(const OmplPlanner&) = delete;
  OmplPlanner& operator=(const OmplPlanner&) = delete;

  /// As FlexiblePrm::set_query (the same checks and InputError); widens the grasp box to
  /// contain both grasps. Rigid options are not supported (throws std::invalid_argument).
  void set_query(const Configuration& start, const Configuration& goal);

  /// Runs the planner until it finds a path or `condition` is reached, with motions checked as
  /// its steps and valid motions as its nodes (deterministic budgets, unlike time).
  /// `solved` means an exact solution whose edges all replay (dense_path()).
  PlannerStatus solve(const TerminationCondition& condition);

  /// Dense path of the last successful solve(), as FlexiblePrm::path().
  const std::vector<Configuration>& path() const { return path_; }

  OmplPlannerStats stats() const { return stats_; }
  /// Every parameter of the planner set up by the last set_query(), by OMPL's names, in OMPL's
  /// text form: the defaults OMPL derived from the space (e.g. "range") and those given.
  const std::map<std::string, std::string>& planner_settings() const { return settings_; }
  const LocalPlanner& local_planner() const { return local_planner_; }
  const PlannerOptions& options() const { return options_; }

 private:
  struct Problem;  // OMPL objects

  const Plate& plate_;
  const ShapeSolver& solver_;
  const ConfigurationValidator& validator_;
  PlannerOptions options_;
  std::string name_;
  PlannerParameters parameters_;
  LocalPlanner local_planner_;
  std::unique_ptr<Problem> problem_;
  std::vector<Configuration> path_;
  OmplPlannerStats stats_;
  std::map<std::string, std::string> settings_;
};

}  // namespace fprm::ompl_bridge
