#pragma once
/// The poses and plates the geometry answers for (docs/input-limits.md). Collision queries
/// (geometry/collision_world.hpp) answer "in collision", clearance 0, for anything else, so
/// that an overflow can never pass for free space.

#include "fprm/geometry/rigid_transform.hpp"
#include "fprm/geometry/triangle_mesh.hpp"

namespace fprm {

/// Every component finite, |t_i| <= limits::kMaxCoordinate and |r| <= limits::kMaxAngle.
bool pose_in_range(const Pose& pose);

/// Every vertex coordinate finite and within +-limits::kMaxCoordinate (true for no vertices).
bool mesh_in_range(const TriangleMesh& mesh);

}  // namespace fprm
