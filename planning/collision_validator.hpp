#pragma once
/// ConfigurationValidator backed by the geometry module: the triangulated plate against a
/// CollisionWorld, the plate's thickness, the scene's safety clearance, and the workspace box.

#include <Eigen/Geometry>
#include <cstdint>

#include "fprm/geometry/collision_world.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/planning/configuration_validator.hpp"

namespace fprm {

/// What the scene asks of every configuration (docs/scene-format.md `workspace`, `clearance`).
struct ValidityRules {
  Eigen::AlignedBox3d workspace;  ///< the plate frame's translation must lie in it
  double clearance = 0.0;         ///< m between the plate's solid and the obstacles; 0: no contact
  PlateMeshOptions mesh;          ///< how the midsurface is triangulated for the checks
};

/// The least distance (m) the triangulated midsurface must keep from the obstacles so that the
/// plate's solid (the midsurface thickened by h/2 each side) keeps `rules.clearance`: h/2 +
/// clearance + the mesh's chordal tolerance (the true midsurface lies within it of the mesh).
double required_midsurface_distance(const Plate& plate, const ValidityRules& rules);

/// Valid = translation inside the workspace and the midsurface mesh at least
/// required_midsurface_distance from the obstacles; the margin is the mesh's distance beyond
/// that (exact, CollisionWorld::clearance_up_to). The plate is meshed and its collision model
/// built once per shape, whatever the number of poses (each thread keeps its last one). Thread-safe
/// (CollisionWorld's queries are).
class CollisionValidator final : public ConfigurationValidator {
 public:
  /// `world` must outlive the validator.
  CollisionValidator(const Plate& plate, const CollisionWorld& world, ValidityRules rules);

  std::string explain(const Configuration& configuration) const override;

  const ValidityRules& rules() const { return rules_; }

 protected:
  std::size_t evaluate(const ControlPoints& shape, std::span<const Pose> poses, double cap,
                       bool stop_at_invalid, std::vector<double>& margin) const override;

 private:
  PlateCollisionModel model(const ControlPoints& shape) const;
  // model(shape), reused while a thread asks for the same shape; nullptr when it cannot be meshed.
  const PlateCollisionModel* cached_model(const ControlPoints& shape) const;

  Plate plate_;
  double required_;  // required_midsurface_distance
  const CollisionWorld& world_;
  ValidityRules rules_;
  std::uint64_t id_;
};

}  // namespace fprm
