#include "meshes/generator/voxel_cavity.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

namespace fprm::meshgen {
namespace {

std::vector<Eigen::Vector3d> random_points(std::size_t count) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> along(0.0, 0.2), across(-0.01, 0.01);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < count; ++i)
    points.emplace_back(along(engine), across(engine), 0.3 * along(engine));
  return points;
}

TEST(VoxelCavity, EveryShellPointKeepsTheClearance) {
  // Cross-check against brute force: every vertex and face centre of the shell is at least the
  // clearance from every input point (a shell voxel's points all are).
  const std::vector<Eigen::Vector3d> points = random_points(300);
  const CavityOptions options{0.004, 0.01, 0.008};
  const TriangleMesh mesh = voxel_cavity(points, options);
  ASSERT_FALSE(mesh.triangles.empty());
  double nearest = 1e9;
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Eigen::Vector3d centre =
        (mesh.vertices[std::size_t(t[0])] + mesh.vertices[std::size_t(t[1])] +
         mesh.vertices[std::size_t(t[2])]) /
        3.0;
    for (const Eigen::Vector3d& p : points) nearest = std::min(nearest, (centre - p).norm());
  }
  for (const Eigen::Vector3d& v : mesh.vertices)
    for (const Eigen::Vector3d& p : points) nearest = std::min(nearest, (v - p).norm());
  EXPECT_GE(nearest, options.clearance);
  // ... and not far more: the free space hugs the points within a few voxels.
  EXPECT_LE(nearest, options.clearance + 5.0 * options.voxel);
}

TEST(VoxelCavity, ShellIsClosedAndOutwardOriented) {
  // A closed, outward-oriented surface (T-junctions allowed): its area-weighted normals sum to
  // zero, and the volume it encloses (divergence theorem) is positive and a whole number of
  // voxels.
  const double voxel = 0.005;
  const TriangleMesh mesh = voxel_cavity(random_points(100), {voxel, 0.008, 0.01});
  Eigen::Vector3d normals = Eigen::Vector3d::Zero();
  double volume = 0.0, area = 0.0;
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices[std::size_t(t[0])];
    const Eigen::Vector3d& b = mesh.vertices[std::size_t(t[1])];
    const Eigen::Vector3d& c = mesh.vertices[std::size_t(t[2])];
    const Eigen::Vector3d n = 0.5 * (b - a).cross(c - a);
    normals += n;
    area += n.norm();
    volume += a.dot(n) / 3.0;
  }
  EXPECT_LE(normals.norm(), 1e-9 * area);
  const double voxels = volume / (voxel * voxel * voxel);
  EXPECT_GT(voxels, 100.0);
  EXPECT_NEAR(voxels, std::round(voxels), 1e-6 * voxels);
}

}  // namespace
}  // namespace fprm::meshgen
