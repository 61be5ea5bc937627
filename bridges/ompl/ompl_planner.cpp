#include "fprm/bridges/ompl/ompl_planner.hpp"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <stdexcept>

#include "fprm/bridges/ompl/local_planner_motion_validator.hpp"
#include "fprm/bridges/ompl/planner_registry.hpp"
#include "fprm/bridges/ompl/plate_problem.hpp"
#include "fprm/bridges/ompl/solution_path.hpp"
#include "fprm/planning/query_endpoint.hpp"

namespace fprm::ompl_bridge {

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

/// Sets `parameters` on `planner` through its ParamSet; throws std::invalid_argument naming the
/// first one it does not have or whose value it refuses.
void set_parameters(ob::Planner& planner, const std::string& name,
                    const PlannerParameters& parameters) {
  for (const auto& [key, value] : parameters) {
    ob::ParamSet& known = planner.params();
    if (!known.hasParam(key)) {
      std::vector<std::string> names;
      known.getParamNames(names);
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      throw std::invalid_argument(name + " has no parameter '" + key +
                                  "' (it has: " + (list.empty() ? "none" : list) + ")");
    }
    // OMPL says no by returning false or, for a value that is not a number, by throwing.
    std::string why;
    try {
      if (!known.setParam(key, value)) why = "refused";
    } catch (const std::exception& error) {
      why = error.what();
    }
    if (!why.empty())
      throw std::invalid_argument(name + " refuses the value '" + value + "' of its parameter '" +
                                  key + "': " + why);
  }
}

}  // namespace

std::string planner_parameters_error(const std::string& name, const PlannerParameters& parameters) {
  if (parameters.empty()) return "";
  // A planner declares its parameters whatever its space; a one-dimensional one is enough to
  // ask it.
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(1);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  // Asking is not planning: OMPL's messages about the throwaway planner are not the caller's.
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  std::string error;
  try {
    set_parameters(*make_planner(name, si), name, parameters);
  } catch (const std::invalid_argument& refused) {
    error = refused.what();
  }
  ompl::msg::setLogLevel(level);
  return error;
}

struct OmplPlanner::Problem {
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;
};

OmplPlanner::OmplPlanner(const Plate& plate, const ShapeSolver& solver,
                         const ConfigurationValidator& validator, const PlannerOptions& options,
                         const std::string& name, PlannerParameters parameters)
    : plate_(plate),
      solver_(solver),
      validator_(validator),
      options_(resolved(options, plate)),
      name_(name),
      parameters_(std::move(parameters)),
      local_planner_(plate, solver, validator, local_planner_options(options_)) {
  if (!is_planner_name(name)) throw std::invalid_argument("unknown OMPL planner " + name);
  if (options_.rigid) throw std::invalid_argument("OMPL planners have no rigid baseline");
  // Bad parameters fail here, before a query's start and goal are solved.
  if (const std::string error = planner_parameters_error(name_, parameters_); !error.empty())
    throw std::invalid_argument(error);
}

OmplPlanner::~OmplPlanner() = default;

void OmplPlanner::set_query(const Configuration& start, const Configuration& goal) {
  const Configuration s = checked_query_endpoint(solver_, validator_, start, "start");
  const Configuration g = checked_query_endpoint(solver_, validator_, goal, "goal");
  path_.clear();
  for (const Grasp& q : {s.grasp, g.grasp}) include_grasp(options_.grasp_bounds, q);
  problem_ = std::make_unique<Problem>();
  problem_->si = make_space_information(plate_, solver_, validator_, local_planner_, options_);
  problem_->pdef = make_problem_definition(problem_->si, s, g);
  problem_->planner = make_planner(name_, problem_->si);
  set_parameters(*problem_->planner, name_, parameters_);
  problem_->planner->setProblemDefinition(problem_->pdef);
  problem_->planner->setup();
  settings_.clear();
  problem_->planner->params().getParams(settings_);
}

PlannerStatus OmplPlanner::solve(const TerminationCondition& condition) {
  if (!problem_) return PlannerStatus::no_query;
  path_.clear();
  stats_ = OmplPlannerStats{};
  const std::uint64_t solves = solver_.solves(), checks = validator_.checks();
  const auto& motions =
      static_cast<const LocalPlannerMotionValidator&>(*problem_->si->getMotionValidator());
  const std::uint64_t motions_before = motions.motions(), valid_before = motions.valid_motions();
  const std::uint64_t invalid_targets_before = motions.invalid_targets();
  constexpr LocalPlanOutcome kFailures[] = {
      LocalPlanOutcome::rigid_motion_invalid, LocalPlanOutcome::inadmissible,
      LocalPlanOutcome::deformation_invalid, LocalPlanOutcome::snap_through,
      LocalPlanOutcome::shape_mismatch};
  std::vector<std::uint64_t> failures_before;
  for (const LocalPlanOutcome outcome : kFailures)
    failures_before.push_back(motions.outcomes(outcome));
  const ob::PlannerStatus status = problem_->planner->solve(ob::PlannerTerminationCondition([&] {
    return condition.reached(motions.valid_motions() - valid_before,
                             motions.motions() - motions_before);
  }));
  stats_.ompl_status = status.asString();
  ob::PlannerData data(problem_->si);
  problem_->planner->getPlannerData(data);
  stats_.graph_states = data.numVertices();
  stats_.graph_motions = data.numEdges();
  stats_.motions_checked = motions.motions() - motions_before;
  stats_.motions_valid = motions.valid_motions() - valid_before;
  stats_.motion_failures.emplace_back("end state invalid",
                                      motions.invalid_targets() - invalid_targets_before);
  for (std::size_t k = 0; k < std::size(kFailures); ++k)
    stats_.motion_failures.emplace_back(std::string(to_string(kFailures[k])),
                                        motions.outcomes(kFailures[k]) - failures_before[k]);
  PlannerStatus result = PlannerStatus::budget_exhausted;
  if (status == ob::PlannerStatus::EXACT_SOLUTION) {
    auto& solution = *problem_->pdef->getSolutionPath()->as<og::PathGeometric>();
    const auto& space = *problem_->si->getStateSpace()->as<PlateStateSpace>();
    std::vector<Configuration> states;
    for (const ob::State* state : solution.getStates())
      states.push_back(space.configuration(state));
    stats_.solution_states = states.size();
    if (auto dense = dense_path(local_planner_, states)) {
      path_ = std::move(*dense);
      result = PlannerStatus::solved;
    }
  }
  stats_.equilibria = solver_.solves() - solves;
  stats_.collision_checks = validator_.checks() - checks;
  return result;
}

}  // namespace fprm::ompl_bridge
