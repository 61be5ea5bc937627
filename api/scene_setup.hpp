#pragma once
/// What planning and validating both build from a scene: the obstacles, the validity rules, and
/// the scene's start and goal as planner configurations.

#include "fprm/geometry/collision_world.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/collision_validator.hpp"
#include "fprm/planning/configuration.hpp"

namespace fprm {

/// A scene made ready for planning or checking; immovable (the validator refers to the world).
/// Thread-safe for concurrent const use.
struct SceneSetup {
  /// Loads the scene's obstacle meshes; throws InputError naming a mesh file that is bad.
  explicit SceneSetup(const Scene& scene);
  SceneSetup(const SceneSetup&) = delete;
  SceneSetup& operator=(const SceneSetup&) = delete;

  CollisionWorld world;
  CollisionValidator validator;
  Configuration start, goal;  ///< shapes empty when the scene gives no control points
};

}  // namespace fprm
