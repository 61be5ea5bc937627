#include "fprm/planning/random_walk.hpp"

#include <algorithm>
#include <optional>
#include <utility>

#include "fprm/planning/random_streams.hpp"
#include "fprm/planning/replayed_extension.hpp"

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
    legs_.fetch_add(1, std::memory_order_relaxed);
    std::uint64_t solves = 0;
    bool reached = false;
    std::optional<Configuration> end =
        replayed_extension(context_.planner, current, grasp, pose, solves, &reached, &condition);
    solves_.fetch_add(solves, std::memory_order_relaxed);
    if (end) {
      current = std::move(*end);
      chain.push_back(current);
    }
    // Reflect: a fresh random direction, mirrored into the half-space away from the last one
    // when that one was blocked.
    Eigen::VectorXd fresh = uniform_direction(engine, dimension);
    const double along = fresh.dot(direction);
    if (!reached && along > 0.0) fresh -= 2.0 * along * direction;
    direction = fresh.normalized();
  }
  return walk;
}

}  // namespace fprm
