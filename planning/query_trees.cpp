#include "fprm/planning/query_trees.hpp"

#include <algorithm>

#include "fprm/planning/random_streams.hpp"
#include "fprm/planning/replayed_extension.hpp"

namespace fprm {

namespace {

// Halvings of a wrench step's draw before a straight step replaces it: each costs one coarse
// integration of the elastica, and 6 take the change of the wrench down to 1/64 of its draw.
constexpr int kWrenchHalvings = 6;

}  // namespace

QueryTrees::QueryTrees(const MoveContext& context)
    : context_(context),
      range_(planner_tuning::kTreeStepResolutions * context.options.resolution),
      wrench_(context.plate, range_) {}

Configuration QueryTrees::target(std::mt19937_64& engine) const {
  const Eigen::AlignedBox3d& w = context_.options.workspace;
  Configuration target;
  target.grasp = uniform_grasp(engine, context_.options.grasp_bounds);
  for (int d = 0; d < 3; ++d) target.pose.translation[d] = uniform(engine, w.min()[d], w.max()[d]);
  target.pose.rotation = uniform_rotation_vector(engine);
  return target;
}

std::optional<Configuration> QueryTrees::step(const Configuration& from,
                                              const Configuration& target,
                                              const ConfigurationMetric& metric, bool* whole,
                                              const TerminationCondition* stop) const {
  // The rigid baseline keeps the grasp (and so the shape) of every node, bit for bit.
  Configuration aim = target;
  if (context_.options.rigid) aim.grasp = from.grasp;
  const double distance = metric.distance(from, aim);
  if (!(distance > 0.0)) return std::nullopt;
  const double s = std::min(1.0, range_ / distance);
  const Grasp grasp = context_.options.rigid ? from.grasp : interpolate(from.grasp, aim.grasp, s);
  return extension(from, grasp, interpolate(from.pose, aim.pose, s), whole, stop);
}

std::optional<Configuration> QueryTrees::explore(const Configuration& from,
                                                 const Configuration& target,
                                                 std::mt19937_64& engine,
                                                 const ConfigurationMetric& metric,
                                                 const TerminationCondition* stop) const {
  if (context_.options.rigid || context_.options.tree_steps != TreeSteps::wrench)
    return step(from, target, metric, nullptr, stop);
  Eigen::Vector3d draw;
  for (int i = 0; i < 3; ++i) draw[i] = uniform(engine, -1.0, 1.0);
  const double fraction = uniform(engine, 0.0, 1.0);
  const std::optional<StartWrench> start = wrench_.fit(from.grasp, from.shape);
  if (!start) return step(from, target, metric, nullptr, stop);
  // The pose's share of the metric distance: the grasp held.
  const double pose_distance = metric.distance(from, Configuration{from.grasp, target.pose, {}});
  const double s = pose_distance > 0.0 ? std::min(1.0, fraction * range_ / pose_distance) : 0.0;
  Configuration aim{wrench_.aim(*start, draw), interpolate(from.pose, target.pose, s), {}};
  // At most a step long in grasp: a stiff direction can turn a small change of the wrench into
  // a long way, so the draw is halved until the grasp's move fits.
  const auto too_long = [&] {
    return metric.distance(from, Configuration{aim.grasp, from.pose, {}}) > range_;
  };
  for (int halving = 0; halving < kWrenchHalvings && too_long(); ++halving) {
    draw *= 0.5;
    aim.grasp = wrench_.aim(*start, draw);
  }
  if (too_long()) return step(from, target, metric, nullptr, stop);
  return extension(from, aim.grasp, aim.pose, nullptr, stop);
}

std::optional<Configuration> QueryTrees::extension(const Configuration& from, const Grasp& grasp,
                                                   const Pose& pose, bool* whole,
                                                   const TerminationCondition* stop) const {
  std::uint64_t solves = 0;
  std::optional<Configuration> reached =
      replayed_extension(context_.planner, from, grasp, pose, solves, whole, stop);
  solves_.fetch_add(solves, std::memory_order_relaxed);
  return reached;
}

}  // namespace fprm
