#pragma once
// What plan and validate both build from a scene: the obstacles, the validity rules, and the
// scene's start and goal as planner configurations.

#include <memory>

#include "fprm/geometry/collision_world.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/collision_validator.hpp"
#include "fprm/planning/configuration.hpp"

namespace fprm::cli {

/// A scene made ready for planning or checking; immovable (the validator refers to the world).
struct SceneSetup {
  explicit SceneSetup(const Scene& scene);
  SceneSetup(const SceneSetup&) = delete;
  SceneSetup& operator=(const SceneSetup&) = delete;

  CollisionWorld world;
  CollisionValidator validator;
  Configuration start, goal;  ///< shapes empty when the scene gives no control points
};

}  // namespace fprm::cli
