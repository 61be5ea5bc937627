#include "fprm/planning/box_world_validator.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

BoxWorldValidator::BoxWorldValidator(const Plate& plate, BoxWorld world, int length_samples,
                                     int width_samples)
    : plate_(plate),
      world_(std::move(world)),
      length_samples_(length_samples),
      width_samples_(width_samples) {
  if (length_samples < 2 || width_samples < 2)
    throw std::invalid_argument("BoxWorldValidator: need at least 2 samples each way");
}

Eigen::Matrix3Xd BoxWorldValidator::surface_points(const ControlPoints& shape) const {
  const Eigen::Matrix2Xd midline = shape_samples(plate_, shape, length_samples_);
  Eigen::Matrix3Xd points(3, length_samples_ * width_samples_);
  for (int j = 0; j < width_samples_; ++j) {
    const double x2 = plate_.width * (static_cast<double>(j) / (width_samples_ - 1) - 0.5);
    for (int i = 0; i < length_samples_; ++i)
      points.col(j * length_samples_ + i) << midline(0, i), x2, midline(1, i);
  }
  return points;
}

double BoxWorldValidator::gap(const Eigen::Matrix3Xd& local, const Pose& pose) const {
  const Eigen::Matrix3Xd world =
      (rotation_matrix(pose.rotation) * local).colwise() + pose.translation;
  double least = std::numeric_limits<double>::infinity();
  for (const Eigen::AlignedBox3d& box : world_.obstacles)
    for (Eigen::Index k = 0; k < world.cols(); ++k)
      // exteriorDistance is 0 inside the box, so a point inside has no gap either.
      least = std::min(least, box.exteriorDistance(Eigen::Vector3d(world.col(k))));
  return least - world_.clearance;
}

std::size_t BoxWorldValidator::evaluate(const ControlPoints& shape, std::span<const Pose> poses,
                                        double cap, bool stop_at_invalid,
                                        std::vector<double>& margin) const {
  const Eigen::Matrix3Xd local = surface_points(shape);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (world_.workspace.contains(poses[i].translation)) {
      const double beyond = gap(local, poses[i]);
      if (beyond > 0.0) margin[i] = std::min(beyond, cap);
    }
    if (margin[i] == kInvalid && stop_at_invalid) return i + 1;
  }
  return poses.size();
}

std::string BoxWorldValidator::explain(const Configuration& configuration) const {
  if (!world_.workspace.contains(configuration.pose.translation))
    return "translation outside the workspace";
  if (!(gap(surface_points(configuration.shape), configuration.pose) > 0.0))
    return world_.clearance > 0.0 ? "in collision or closer than the clearance to an obstacle"
                                  : "in collision with an obstacle";
  return "valid";
}

}  // namespace fprm
