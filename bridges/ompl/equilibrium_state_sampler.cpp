#include "fprm/bridges/ompl/equilibrium_state_sampler.hpp"

#include "fprm/bridges/ompl/plate_state_space.hpp"
#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/mechanics/grasp.hpp"

namespace fprm::ompl_bridge {

namespace ob = ompl::base;

namespace {

/// Grasps drawn per sampleUniform() before it gives up and returns an inadmissible state (which
/// the validity checker rejects, so the planner simply draws again): a bound against a grasp box
/// without admissible grasps, not a tuning knob. In the default box about one grasp in five is
/// reachable by an inextensible plate.
constexpr int kMaxGraspDraws = 1000;

}  // namespace

EquilibriumStateSampler::EquilibriumStateSampler(const PlateStateSpace* space)
    : ob::StateSampler(space), plate_space_(*space) {
  rng_.setLocalSeed(space->next_sampler_seed());
}

void EquilibriumStateSampler::sampleUniform(ob::State* state) {
  const GraspBounds& b = plate_space_.grasp_bounds();
  const Eigen::AlignedBox3d& w = plate_space_.workspace();
  Configuration c;
  for (int d = 0; d < 3; ++d) c.pose.translation[d] = rng_.uniformReal(w.min()[d], w.max()[d]);
  double q[4];  // x, y, z, w
  rng_.quaternion(q);
  const Eigen::AngleAxisd rotation(Eigen::Quaterniond(q[3], q[0], q[1], q[2]));
  c.pose.rotation = rotation.angle() * rotation.axis();
  for (int draw = 0; draw < kMaxGraspDraws; ++draw) {
    c.grasp = Grasp{rng_.uniformReal(b.min.x1, b.max.x1), rng_.uniformReal(b.min.x3, b.max.x3),
                    rng_.uniformReal(b.min.theta, b.max.theta)};
    if (!grasp_reachable(plate_space_.plate(), c.grasp)) continue;
    ShapeResult solved = plate_space_.solver().solve(c.grasp);
    if (!solved.admissible) continue;
    c.shape = std::move(solved.shape);
    plate_space_.set_configuration(state, c, true);
    return;
  }
  plate_space_.set_configuration(state, c, false);
}

void EquilibriumStateSampler::sampleUniformNear(ob::State* state, const ob::State* near,
                                                double distance) {
  sample_around(state, near, distance, false);
}

void EquilibriumStateSampler::sampleGaussian(ob::State* state, const ob::State* mean,
                                             double std_dev) {
  sample_around(state, mean, std_dev, true);
}

void EquilibriumStateSampler::sample_around(ob::State* state, const ob::State* near, double spread,
                                            bool gaussian) {
  const Configuration center = plate_space_.configuration(near);
  const double L = plate_space_.plate().length;
  const auto draw = [&](double scale) {
    return gaussian ? rng_.gaussian(0.0, scale) : rng_.uniformReal(-scale, scale);
  };
  Configuration c = center;
  c.grasp.x1 += draw(spread);
  c.grasp.x3 += draw(spread);
  c.grasp.theta += draw(spread / L);
  for (int d = 0; d < 3; ++d) c.pose.translation[d] += draw(spread);
  const Eigen::Vector3d turn(draw(spread / L), draw(spread / L), draw(spread / L));
  c.pose.rotation = rotation_vector(rotation_matrix(center.pose.rotation) * rotation_matrix(turn));
  plate_space_.set_configuration(state, c, false);
  plate_space_.enforceBounds(state);
  plate_space_.solve_shape(state, &center);
}

}  // namespace fprm::ompl_bridge
