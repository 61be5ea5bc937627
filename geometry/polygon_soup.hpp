#pragma once
/// What fprm's mesh readers return (ply_reader.hpp, off_reader.hpp): the file's points and
/// polygons as it holds them, before read_mesh merges vertices and triangulates.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace fprm {

/// Points and polygons (vertex indices into `points`) as a file holds them.
struct PolygonSoup {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::vector<std::size_t>> polygons;
};

}  // namespace fprm
