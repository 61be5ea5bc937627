#pragma once
/// Is one configuration of a scene's plate valid — within the elastic limits, inside the
/// workspace, and free of the obstacles by the scene's clearance — and how far it stays
/// (`fprm check`, docs/commands.md).

#include <string>

#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/equilibrium.hpp"

namespace fprm {

/// Which equilibrium a check solves for where a grasp has several.
enum class WarmStart { none, start, goal };

/// The verdict on one configuration. Plain value; distances in m.
struct ConfigurationCheck {
  Grasp grasp;
  Pose pose;
  /// The equilibrium solved for the grasp in the plate's model (for the elastica, its summary as
  /// SolvedShape::equilibrium gives it: control points its Bézier fit).
  Equilibrium shape;
  ElasticCheck elastic;
  bool in_workspace = false;
  bool in_collision = false;
  /// Between the plate's solid (the midsurface thickened by h/2 each side, less the mesh's
  /// chordal error, docs/geometry.md) and the obstacles; negative or infinite as computed.
  double clearance = 0.0;
  double midsurface_clearance = 0.0;  ///< exact distance of the midsurface mesh
  double ray_clearance_upper_bound = 0.0;
  double required_clearance = 0.0;  ///< the scene's clearance
  bool valid = false;  ///< admissible, stable, in the workspace, and keeping the clearance
};

/// Solves the grasp's equilibrium (from the scene's start or goal control points with
/// `warm_start`, else the default start) and checks it at `pose` against the scene. Throws
/// InputError naming the scene when `warm_start` asks for control points it does not give,
/// std::runtime_error when the solver does not converge. Loads the scene's meshes each call.
ConfigurationCheck check_configuration(const Scene& scene, const Grasp& grasp, const Pose& pose,
                                       WarmStart warm_start = WarmStart::none);

}  // namespace fprm
