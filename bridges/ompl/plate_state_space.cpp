#include "fprm/bridges/ompl/plate_state_space.hpp"

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "fprm/bridges/ompl/equilibrium_state_sampler.hpp"
#include "fprm/planning/random_streams.hpp"

namespace fprm::ompl_bridge {

namespace ob = ompl::base;

namespace {

using Vector = ob::RealVectorStateSpace::StateType;
using Rotation = ob::SO3StateSpace::StateType;

std::shared_ptr<ob::RealVectorStateSpace> box_space(const Eigen::Vector3d& lo,
                                                    const Eigen::Vector3d& hi) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int d = 0; d < 3; ++d) {
    bounds.setLow(unsigned(d), lo[d]);
    bounds.setHigh(unsigned(d), hi[d]);
  }
  space->setBounds(bounds);
  return space;
}

Eigen::Vector3d grasp_vector(const Grasp& g) { return {g.x1, g.x3, g.theta}; }

Eigen::Vector3d rotation_vector_of(const Rotation& q) {
  const Eigen::AngleAxisd axis_angle(Eigen::Quaterniond(q.w, q.x, q.y, q.z));
  return axis_angle.angle() * axis_angle.axis();
}

void set_rotation(Rotation& q, const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  const Eigen::Quaterniond quaternion =
      angle > 0.0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle))
                  : Eigen::Quaterniond::Identity();
  q.x = quaternion.x();
  q.y = quaternion.y();
  q.z = quaternion.z();
  q.w = quaternion.w();
}

// The configuration without its shape: all that the metric reads.
Configuration pose_and_grasp(const ob::State* state) {
  const auto* s = state->as<PlateStateSpace::StateType>();
  const auto* g = s->as<Vector>(PlateStateSpace::kGrasp);
  const auto* t = s->as<Vector>(PlateStateSpace::kTranslation);
  Configuration c;
  c.grasp = Grasp{g->values[0], g->values[1], g->values[2]};
  c.pose.translation << t->values[0], t->values[1], t->values[2];
  c.pose.rotation = rotation_vector_of(*s->as<Rotation>(PlateStateSpace::kRotation));
  return c;
}

/// The translation, in cells of 1 / kProjectionCells of the workspace per axis (OMPL's own
/// default splits a projection's extent in 20, magic::PROJECTION_DIMENSION_SPLITS). Its bounds
/// and cell sizes come from the workspace: OMPL would otherwise estimate them by sampling states,
/// each an equilibrium solve.
class TranslationProjection : public ob::ProjectionEvaluator {
 public:
  static constexpr double kProjectionCells = 20.0;

  explicit TranslationProjection(const PlateStateSpace* space)
      : ob::ProjectionEvaluator(space), workspace_(space->workspace()) {}

  unsigned int getDimension() const override { return 3; }

  void defaultCellSizes() override {
    cellSizes_.resize(3);
    bounds_.resize(3);
    for (unsigned d = 0; d < 3; ++d) {
      bounds_.low[d] = workspace_.min()[d];
      bounds_.high[d] = workspace_.max()[d];
      cellSizes_[d] = std::max(workspace_.sizes()[d], 1e-9) / kProjectionCells;
    }
  }

  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    const auto* t =
        state->as<PlateStateSpace::StateType>()->as<Vector>(PlateStateSpace::kTranslation);
    projection = Eigen::Map<const Eigen::Vector3d>(t->values);
  }

 private:
  Eigen::AlignedBox3d workspace_;
};

}  // namespace

PlateStateSpace::PlateStateSpace(const Plate& plate, const ShapeSolver& solver,
                                 const GraspBounds& grasps, const Eigen::AlignedBox3d& workspace)
    : plate_(plate),
      solver_(solver),
      metric_(plate.length),
      grasps_(grasps),
      workspace_(workspace) {
  setName("Plate" + getName());
  addSubspace(box_space(grasp_vector(grasps.min), grasp_vector(grasps.max)), 1.0);
  addSubspace(box_space(workspace.min(), workspace.max()), 1.0);
  addSubspace(std::make_shared<ob::SO3StateSpace>(), plate.length);
  components_[kGrasp]->setName("grasp");
  components_[kTranslation]->setName("translation");
  components_[kRotation]->setName("rotation");
  lock();
}

Configuration PlateStateSpace::configuration(const ob::State* state) const {
  Configuration c = pose_and_grasp(state);
  c.shape = state->as<StateType>()->shape;
  return c;
}

void PlateStateSpace::set_configuration(ob::State* state, const Configuration& c,
                                        bool admissible) const {
  auto* s = state->as<StateType>();
  auto* g = s->as<Vector>(kGrasp);
  auto* t = s->as<Vector>(kTranslation);
  g->values[0] = c.grasp.x1;
  g->values[1] = c.grasp.x3;
  g->values[2] = c.grasp.theta;
  for (unsigned d = 0; d < 3; ++d) t->values[d] = c.pose.translation[d];
  set_rotation(*s->as<Rotation>(kRotation), c.pose.rotation);
  s->shape = c.shape;
  s->admissible = admissible;
}

void PlateStateSpace::solve_shape(ob::State* state, const Configuration* from) const {
  const Configuration c = pose_and_grasp(state);
  const bool warm = from != nullptr && from->shape.cols() > 0;
  ShapeResult solved =
      warm ? solver_.solve(c.grasp, from->shape, from->grasp) : solver_.solve(c.grasp);
  auto* s = state->as<StateType>();
  s->shape = std::move(solved.shape);
  s->admissible = solved.admissible;
}

double PlateStateSpace::distance(const ob::State* a, const ob::State* b) const {
  return metric_.distance(pose_and_grasp(a), pose_and_grasp(b));
}

double PlateStateSpace::getMaximumExtent() const {
  const double L = plate_.length;
  const Eigen::Vector3d grasp = (grasp_vector(grasps_.max) - grasp_vector(grasps_.min))
                                    .cwiseProduct(Eigen::Vector3d(1, 1, L));
  return std::sqrt(workspace_.diagonal().squaredNorm() + std::pow(std::numbers::pi * L, 2) +
                   grasp.squaredNorm());
}

bool PlateStateSpace::equalStates(const ob::State* a, const ob::State* b) const {
  return CompoundStateSpace::equalStates(a, b) &&
         a->as<StateType>()->shape == b->as<StateType>()->shape;
}

void PlateStateSpace::copyState(ob::State* destination, const ob::State* source) const {
  CompoundStateSpace::copyState(destination, source);
  auto* to = destination->as<StateType>();
  const auto* from = source->as<StateType>();
  to->shape = from->shape;
  to->admissible = from->admissible;
}

void PlateStateSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                                  ob::State* state) const {
  if (t <= 0.0 || t >= 1.0) {
    copyState(state, t <= 0.0 ? from : to);
    return;
  }
  const Configuration a = configuration(from), b = pose_and_grasp(to);
  Configuration c;
  c.grasp = fprm::interpolate(a.grasp, b.grasp, t);
  c.pose = fprm::interpolate(a.pose, b.pose, t);
  set_configuration(state, c, false);
  solve_shape(state, &a);
}

ob::State* PlateStateSpace::allocState() const {
  auto* state = new StateType();
  allocStateComponents(state);
  return state;
}

std::uint64_t PlateStateSpace::next_sampler_seed() const {
  // OMPL's RNG takes 32-bit seeds.
  return splitmix64(sampler_seed_ ^ splitmix64(samplers_.fetch_add(1) + 1)) & 0xffffffffu;
}

ob::StateSamplerPtr PlateStateSpace::allocDefaultStateSampler() const {
  return std::make_shared<EquilibriumStateSampler>(this);
}

void PlateStateSpace::registerProjections() {
  registerDefaultProjection(std::make_shared<TranslationProjection>(this));
}

void PlateStateSpace::printState(const ob::State* state, std::ostream& out) const {
  const Configuration c = configuration(state);
  out << "grasp [" << c.grasp.x1 << ", " << c.grasp.x3 << ", " << c.grasp.theta
      << "], translation [" << c.pose.translation.transpose() << "], rotation ["
      << c.pose.rotation.transpose() << "], " << c.shape.cols() << " control points"
      << (state->as<StateType>()->admissible ? "" : " (not admissible)") << "\n";
}

}  // namespace fprm::ompl_bridge
