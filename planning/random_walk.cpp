#include "fprm/planning/random_walk.hpp"

#include <algorithm>

#include "fprm/planning/random_streams.hpp"

namespace fprm {

MoveChain RandomWalk::walk(const Configuration& origin, std::mt19937_64& engine,
                           const TerminationCondition& condition) const {
  // Direction in metric coordinates: translation (3), rotation vector scaled by L (3), grasp
  // (x1, x3, L theta), so a leg of `leg` metres moves every term comparably
  // (ConfigurationMetric). Each leg is the local planner's extend() toward the point `leg`
  // away, stopping where it is blocked; then the walk reflects.
  const double L = context_.plate.length;
  const double leg = double(context_.options.max_walk_steps) * planner_tuning::kWalkStepFraction *
                     context_.options.resolution;
  const int dimension = context_.options.rigid ? 6 : 9;
  MoveChain walk;
  std::vector<Configuration>& chain = walk.configurations;
  Configuration current = origin;
  Eigen::VectorXd direction = uniform_direction(engine, dimension);
  for (std::size_t reflection = 0; reflection <= context_.options.max_reflections; ++reflection) {
    if (condition.out_of_time()) break;
    Pose pose = current.pose;
    pose.translation += leg * direction.head<3>();
    pose.rotation = rotation_vector(rotation_matrix(leg / L * direction.segment<3>(3)) *
                                    rotation_matrix(current.pose.rotation));
    Grasp grasp = current.grasp;
    if (dimension == 9) {
      const GraspBounds& b = context_.options.grasp_bounds;
      grasp.x1 = std::clamp(grasp.x1 + leg * direction[6], b.min.x1, b.max.x1);
      grasp.x3 = std::clamp(grasp.x3 + leg * direction[7], b.min.x3, b.max.x3);
      grasp.theta = std::clamp(grasp.theta + leg / L * direction[8], b.min.theta, b.max.theta);
    }
    LocalPath path = context_.planner.extend(current, grasp, pose);
    legs_.fetch_add(1, std::memory_order_relaxed);
    solves_.fetch_add(path.solves, std::memory_order_relaxed);
    // A leg that reached its target is exactly what the edge's local plan from current to end
    // replays (plan() is extend() plus the end-shape test, passed at distance zero). A blocked
    // leg's end is kept only if the local planner connects it on its own terms, so that every chain
    // edge replays.
    bool keep = path.configurations.size() > 1 && path.success();
    if (path.configurations.size() > 1 && !keep) {
      const LocalPath replay = context_.planner.plan(current, path.configurations.back());
      solves_.fetch_add(replay.solves, std::memory_order_relaxed);
      keep = replay.success();
    }
    if (keep) {
      current = std::move(path.configurations.back());
      chain.push_back(current);
    }
    // Reflect: a fresh random direction, mirrored into the half-space away from the last one
    // when that one was blocked.
    Eigen::VectorXd fresh = uniform_direction(engine, dimension);
    const double along = fresh.dot(direction);
    if (!path.success() && along > 0.0) fresh -= 2.0 * along * direction;
    direction = fresh.normalized();
  }
  return walk;
}

}  // namespace fprm
