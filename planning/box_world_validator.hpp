#pragma once
/// An analytic scene: axis-aligned box obstacles, tested against points sampled on the plate
/// surface. Exact enough for tests and benchmarks of the planner, independent of any collision
/// library; the sampling spacing must be small against the obstacles' thickness.

#include <Eigen/Geometry>
#include <vector>

#include "fprm/planning/configuration_validator.hpp"

namespace fprm {

struct BoxWorld {
  std::vector<Eigen::AlignedBox3d> obstacles;  ///< world frame, metres
  Eigen::AlignedBox3d workspace;               ///< the box the translation must stay in
  double clearance = 0.0;  ///< a sampled point closer than this to an obstacle is a collision
};

/// Valid if the translation is in the workspace and every sample point of the surface (a grid of
/// `length_samples` midline parameters × `width_samples` across the width) keeps more than
/// `clearance` from every obstacle; the margin is the sample points' least distance beyond it
/// (the sample points only: the thickness is not modelled). Immutable; thread-safe.
class BoxWorldValidator final : public ConfigurationValidator {
 public:
  BoxWorldValidator(const Plate& plate, BoxWorld world, int length_samples = 41,
                    int width_samples = 5);

  std::string explain(const Configuration& configuration) const override;

 protected:
  std::size_t evaluate(const ControlPoints& shape, std::span<const Pose> poses, double cap,
                       bool stop_at_invalid, std::vector<double>& margin) const override;

 private:
  /// 3 x samples surface points in the plate frame.
  Eigen::Matrix3Xd surface_points(const ControlPoints& shape) const;
  /// Least distance of the sample points beyond the clearance (negative: a collision).
  double gap(const Eigen::Matrix3Xd& local, const Pose& pose) const;

  Plate plate_;
  BoxWorld world_;
  int length_samples_;
  int width_samples_;
};

}  // namespace fprm
