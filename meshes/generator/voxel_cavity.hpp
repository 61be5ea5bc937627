#pragma once
/// A closed cavity carved around a set of points: the obstacle is a shell of voxels around the
/// points' neighbourhood, so free space inside it is known to contain that neighbourhood.

#include <Eigen/Core>
#include <vector>

#include "meshes/generator/mesh_builder.hpp"

namespace fprm::meshgen {

struct CavityOptions {
  double voxel = 0.005;    ///< m: edge of a voxel
  double clearance = 0.0;  ///< m: every point of the shell is at least this far from `points`
  double thickness = 0.0;  ///< m: the shell's thickness (at least one voxel is used)
};

/// The boundary of the voxel shell, outward oriented, as rectangles merged within each plane:
/// voxels whose centre lies between clearance + sqrt(3) voxel and that plus thickness from the
/// nearest point's voxel centre (exact Euclidean distance transform), so every point of a shell
/// voxel is at least `clearance` from every point. The surface encloses the shell exactly, but
/// merged rectangles meet other faces in T-junctions, so its edges are not paired.
TriangleMesh voxel_cavity(const std::vector<Eigen::Vector3d>& points, const CavityOptions& options);

}  // namespace fprm::meshgen
