#pragma once
/// ConfigurationValidator backed by the geometry module: the triangulated plate against a
/// CollisionWorld, the scene's safety clearance, and the workspace box.

#include <Eigen/Geometry>

#include "geometry/collision_world.hpp"
#include "geometry/plate_surface.hpp"
#include "planning/configuration_validator.hpp"

namespace fprm {

/// What the scene asks of every configuration (FORMATS.md `workspace`, `clearance`).
struct ValidityRules {
  Eigen::AlignedBox3d workspace;  ///< the plate frame's translation must lie in it
  double clearance = 0.0;         ///< m; 0 forbids contact only
  PlateMeshOptions mesh;          ///< how the plate is triangulated for the checks
};

/// Valid = translation inside the workspace and !world.closer_than(plate, pose, clearance). The
/// plate is meshed and its collision model built once per call, whatever the number of poses.
/// Thread-safe (CollisionWorld's queries are).
class CollisionValidator final : public ConfigurationValidator {
 public:
  /// `world` must outlive the validator.
  CollisionValidator(const Plate& plate, const CollisionWorld& world, ValidityRules rules);

  std::string explain(const Configuration& configuration) const override;

 protected:
  std::size_t check(const ControlPoints& shape, std::span<const Pose> poses, bool stop_at_invalid,
                    std::vector<bool>& valid) const override;

 private:
  PlateCollisionModel model(const ControlPoints& shape) const;

  double width_;
  const CollisionWorld& world_;
  ValidityRules rules_;
};

}  // namespace fprm
