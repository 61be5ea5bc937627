#include "fprm/planning/query_trees.hpp"

#include <algorithm>

#include "fprm/planning/random_streams.hpp"
#include "fprm/planning/replayed_extension.hpp"

namespace fprm {

QueryTrees::QueryTrees(const MoveContext& context)
    : context_(context),
      range_(planner_tuning::kTreeStepResolutions * context.options.resolution) {}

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
                                              const ConfigurationMetric& metric) const {
  // The rigid baseline keeps the grasp (and so the shape) of every node, bit for bit.
  Configuration aim = target;
  if (context_.options.rigid) aim.grasp = from.grasp;
  const double distance = metric.distance(from, aim);
  if (!(distance > 0.0)) return std::nullopt;
  const double s = std::min(1.0, range_ / distance);
  const Grasp grasp = context_.options.rigid ? from.grasp : interpolate(from.grasp, aim.grasp, s);
  std::uint64_t solves = 0;
  std::optional<Configuration> reached = replayed_extension(
      context_.planner, from, grasp, interpolate(from.pose, aim.pose, s), solves);
  solves_.fetch_add(solves, std::memory_order_relaxed);
  return reached;
}

}  // namespace fprm
