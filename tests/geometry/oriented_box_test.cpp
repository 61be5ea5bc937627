#include "fprm/geometry/oriented_box.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "fprm/geometry/plate_surface.hpp"
#include "fprm/geometry/rigid_transform.hpp"
#include "tests/geometry/test_meshes.hpp"

namespace fprm {
namespace {

using V = Eigen::Vector3d;

OrientedBox box(const Eigen::Matrix3d& axes, const V& centre, const V& half) {
  OrientedBox b;
  b.axes = axes;
  b.centre = centre;
  b.half = half;
  return b;
}

// Whether p lies in b, within `slack` along each axis.
bool contains(const OrientedBox& b, const V& p, double slack) {
  const V local = b.axes.transpose() * (p - b.centre);
  return (local.cwiseAbs() - b.half).maxCoeff() <= slack;
}

TEST(OrientedBoxGap, IsTheGapBetweenBoxesSeparatedAlongAnAxis) {
  const Eigen::Matrix3d turn = rotation_matrix(V(0.3, -0.7, 0.2));
  // Two boxes turned alike, one 0.5 beyond the other along their first axis.
  const OrientedBox a = box(turn, V(0.1, 0.2, 0.3), V(1.0, 2.0, 3.0));
  const OrientedBox b = box(turn, a.centre + turn.col(0) * (1.0 + 0.5 + 0.25), V(0.25, 1.0, 1.0));
  EXPECT_NEAR(oriented_box_gap(a, b), 0.5, 1e-12);
  EXPECT_NEAR(oriented_box_gap(b, a), 0.5, 1e-12);
  // Overlapping boxes are not separated.
  const OrientedBox c = box(turn, a.centre + turn.col(1) * 2.5, V(1.0, 1.0, 1.0));
  EXPECT_EQ(oriented_box_gap(a, c), 0.0);
}

TEST(OrientedBoxGap, FindsTheSeparationOfATurnedBoxThatAxisAlignedBoxesMiss) {
  // A thin square turned 45 degrees about z, 0.1 above the plane x + y = 0 along its normal,
  // and a thin square in that plane: their axis-aligned boxes overlap, their oriented ones not.
  Eigen::Matrix3d turn = rotation_matrix(V(0.0, 0.0, 0.25 * std::acos(-1.0)));
  const OrientedBox wall = box(turn, V::Zero(), V(0.0, 1.0, 1.0));
  const OrientedBox plate = box(turn, turn.col(0) * 0.1, V(0.0, 1.0, 1.0));
  EXPECT_NEAR(oriented_box_gap(wall, plate), 0.1, 1e-12);
}

TEST(OrientedBoxGap, NeverExceedsTheDistanceBetweenPointsOfTheBoxes) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), size(0.01, 0.5);
  int separated = 0;
  for (int trial = 0; trial < 300; ++trial) {
    OrientedBox b[2];
    for (OrientedBox& x : b) {
      x.axes = rotation_matrix(V(unit(rng), unit(rng), unit(rng)) * 3.0);
      x.centre = V(unit(rng), unit(rng), unit(rng));
      x.half = V(size(rng), size(rng), size(rng));
    }
    const double gap = oriented_box_gap(b[0], b[1]);
    separated += gap > 0.0;
    // The distance between the boxes is at most that of any two of their points: corners and
    // random points inside.
    for (int k = 0; k < 200; ++k) {
      V p[2];
      for (int s = 0; s < 2; ++s) {
        V local;
        for (int d = 0; d < 3; ++d)
          local[d] = (k < 64 ? ((k >> (3 * s + d)) & 1 ? 1.0 : -1.0) : unit(rng)) * b[s].half[d];
        p[s] = b[s].centre + b[s].axes * local;
      }
      ASSERT_LE(gap, (p[0] - p[1]).norm() + 1e-12) << trial;
    }
  }
  EXPECT_GT(separated, 100);  // the bound was tested where it is positive
}

TEST(PrincipalNodeBoxes, HoldTheirTrianglesAndLieFlatOnATurnedPlane) {
  // A plane tessellated into 20 x 20 squares, turned off the axes: every box is one of a planar
  // patch, so it has no thickness, where its axis-aligned box is as thick as it is wide.
  const Eigen::Matrix3d turn = rotation_matrix(V(0.4, 0.9, -0.3));
  std::vector<std::array<V, 3>> triangles;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) {
      const auto at = [&](int a, int b) { return V(turn * V(0.01 * a, 0.01 * b, 0.0)); };
      triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  std::vector<Eigen::AlignedBox3d> boxes;
  for (const auto& t : triangles) {
    Eigen::AlignedBox3d b;
    for (const V& p : t) b.extend(p);
    boxes.push_back(b);
  }
  std::vector<int> order;
  const std::vector<TreeNode> tree = build_median_tree(boxes, 4, order);
  std::vector<std::array<V, 3>> in_order;
  for (int k : order) in_order.push_back(triangles[k]);
  const std::vector<OrientedBox> oriented = principal_node_boxes(tree, in_order);
  ASSERT_EQ(oriented.size(), tree.size());
  const std::vector<std::pair<int, int>> range = node_ranges(tree);
  for (std::size_t n = 0; n < tree.size(); ++n) {
    EXPECT_LT(oriented[n].half.minCoeff(), 1e-12) << n;
    EXPECT_GT(tree[n].box.sizes().minCoeff(), 1e-3) << n;
    for (int k = range[n].first; k < range[n].second; ++k)
      for (const V& p : in_order[k]) ASSERT_TRUE(contains(oriented[n], p, 1e-12)) << n;
  }
}

TEST(PlateNodeBoxes, HoldTheirVerticesAndAreFlatOnAQuad) {
  const TriangleMesh plate = triangulate_plate(test::s_curve(0.3), 0.05);
  const std::vector<TreeNode> tree = build_range_tree(static_cast<int>(plate.faces.rows()), 2);
  const std::vector<OrientedBox> oriented = plate_node_boxes(tree, plate);
  ASSERT_EQ(oriented.size(), tree.size());
  const std::vector<std::pair<int, int>> range = node_ranges(tree);
  int quads = 0;
  for (std::size_t n = 0; n < tree.size(); ++n) {
    const TreeNode& node = tree[n];
    EXPECT_NEAR(oriented[n].axes.col(1).dot(V::UnitY()), 1.0, 1e-15) << n;
    EXPECT_NEAR((oriented[n].axes.transpose() * oriented[n].axes - Eigen::Matrix3d::Identity())
                    .cwiseAbs()
                    .maxCoeff(),
                0.0, 1e-15);
    for (int k = range[n].first; k < range[n].second; ++k)
      for (int c = 0; c < 3; ++c)
        ASSERT_TRUE(contains(oriented[n], plate.vertices.row(plate.faces(k, c)).transpose(), 1e-12))
            << n;
    // A leaf of two faces of the grid is one planar quad.
    if (node.count == 2 && node.first % 2 == 0) {
      ++quads;
      EXPECT_LT(oriented[n].half.z(), 1e-12) << n;
    }
  }
  EXPECT_GT(quads, 10);
}

}  // namespace
}  // namespace fprm
