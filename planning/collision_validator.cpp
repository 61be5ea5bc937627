#include "planning/collision_validator.hpp"

#include <sstream>

namespace fprm {

CollisionValidator::CollisionValidator(const Plate& plate, const CollisionWorld& world,
                                       ValidityRules rules)
    : width_(plate.width), world_(world), rules_(std::move(rules)) {}

PlateCollisionModel CollisionValidator::model(const ControlPoints& shape) const {
  return PlateCollisionModel(triangulate_plate(BezierCurve(shape), width_, rules_.mesh));
}

std::size_t CollisionValidator::check(const ControlPoints& shape, std::span<const Pose> poses,
                                      bool stop_at_invalid, std::vector<bool>& valid) const {
  const PlateCollisionModel plate = model(shape);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    valid[i] = rules_.workspace.contains(poses[i].translation) &&
               !world_.closer_than(plate, poses[i], rules_.clearance);
    if (!valid[i] && stop_at_invalid) return i + 1;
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
  const PlateCollisionModel plate = model(configuration.shape);
  if (world_.in_collision(plate, configuration.pose)) return "the plate is in collision";
  if (world_.closer_than(plate, configuration.pose, rules_.clearance)) {
    std::ostringstream out;
    out << "the plate is " << world_.clearance(plate, configuration.pose)
        << " m from an obstacle, less than the clearance " << rules_.clearance << " m";
    return out.str();
  }
  return "valid";
}

}  // namespace fprm
