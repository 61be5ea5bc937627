#include "fprm/planning/collision_validator.hpp"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <optional>
#include <sstream>

#include "fprm/geometry/input_error.hpp"
#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

// Validators get distinct ids so that a thread's cached model is never one of another
// validator's (another width or mesh rule).
std::atomic<std::uint64_t> next_validator_id{0};

}  // namespace

double required_midsurface_distance(const Plate& plate, const ValidityRules& rules) {
  return 0.5 * plate.thickness + rules.clearance + rules.mesh.chordal_tolerance;
}

CollisionValidator::CollisionValidator(const Plate& plate, const CollisionWorld& world,
                                       ValidityRules rules)
    : plate_(plate),
      required_(required_midsurface_distance(plate, rules)),
      world_(world),
      rules_(std::move(rules)),
      id_(++next_validator_id) {}

PlateCollisionModel CollisionValidator::model(const ControlPoints& shape) const {
  return PlateCollisionModel(shape_mesh(plate_, shape, rules_.mesh));
}

const PlateCollisionModel* CollisionValidator::cached_model(const ControlPoints& shape) const {
  // The last shape meshed on this thread: the rigid phase of a local plan and the bisection of
  // its steps ask for one shape at many poses, one call each.
  struct LastModel {
    std::uint64_t validator = 0;
    ControlPoints shape;
    std::optional<PlateCollisionModel> model;  // empty: the shape cannot be meshed
  };
  thread_local LastModel last;
  if (last.validator == id_ && last.shape.rows() == shape.rows() &&
      last.shape.cols() == shape.cols() && last.shape == shape)
    return last.model ? &*last.model : nullptr;
  last.validator = id_;
  last.shape = shape;
  last.model.reset();
  try {
    last.model.emplace(model(shape));
  } catch (const InputError&) {
    // A shape too wild to be meshed within the tolerance is no configuration of a real plate.
  }
  return last.model ? &*last.model : nullptr;
}

std::size_t CollisionValidator::evaluate(const ControlPoints& shape, std::span<const Pose> poses,
                                         double cap, bool stop_at_invalid,
                                         std::vector<double>& margin) const {
  const PlateCollisionModel* meshed = cached_model(shape);
  if (!meshed) return stop_at_invalid ? std::min<std::size_t>(1, poses.size()) : poses.size();
  const PlateCollisionModel& plate = *meshed;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (rules_.workspace.contains(poses[i].translation)) {
      if (cap > 0.0) {
        const double beyond = world_.clearance_up_to(plate, poses[i], required_ + cap) - required_;
        if (beyond >= 0.0) margin[i] = beyond;
      } else if (!world_.closer_than(plate, poses[i], required_)) {
        margin[i] = 0.0;
      }
    }
    if (margin[i] == kInvalid && stop_at_invalid) return i + 1;
  }
  return poses.size();
}

std::string CollisionValidator::explain(const Configuration& configuration) const {
  const Eigen::Vector3d& t = configuration.pose.translation;
  if (!rules_.workspace.contains(t)) {
    std::ostringstream out;
    out << "translation [" << t.x() << ", " << t.y() << ", " << t.z()
        << "] is outside the workspace";
    return out.str();
  }
  std::optional<PlateCollisionModel> meshed;
  try {
    meshed.emplace(model(configuration.shape));
  } catch (const InputError& error) {
    return std::string("the plate's shape cannot be meshed: ") + error.what();
  }
  const PlateCollisionModel& plate = *meshed;
  if (world_.in_collision(plate, configuration.pose)) return "the plate is in collision";
  if (world_.closer_than(plate, configuration.pose, required_)) {
    const double midsurface = world_.clearance(plate, configuration.pose);
    std::ostringstream out;
    out.precision(4);
    out << "the plate's midsurface is " << midsurface << " m from an obstacle, so its solid ("
        << plate_.thickness << " m thick, mesh error " << rules_.mesh.chordal_tolerance
        << " m) keeps only " << midsurface - (required_ - rules_.clearance)
        << " m, less than the clearance " << rules_.clearance << " m";
    return out.str();
  }
  return "valid";
}

}  // namespace fprm
