#include "fprm/geometry/pose_range.hpp"

#include "fprm/geometry/input_limits.hpp"

namespace fprm {

bool pose_in_range(const Pose& pose) {
  return pose.translation.allFinite() && pose.rotation.allFinite() &&
         pose.translation.cwiseAbs().maxCoeff() <= limits::kMaxCoordinate &&
         pose.rotation.norm() <= limits::kMaxAngle;
}

bool mesh_in_range(const TriangleMesh& mesh) {
  return mesh.vertices.size() == 0 ||
         (mesh.vertices.allFinite() &&
          mesh.vertices.cwiseAbs().maxCoeff() <= limits::kMaxCoordinate);
}

}  // namespace fprm
