#include "fprm/geometry/triangle_distance.hpp"

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/triangle_distance.h>

#include <cmath>
#include <random>

namespace fprm {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using V = Eigen::Vector3d;

Kernel::Triangle_3 cgal_triangle(const V& a, const V& b, const V& c) {
  return {{a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}, {c.x(), c.y(), c.z()}};
}

// Independent reference for the distance: FCL's PQP-derived triangle distance.
double fcl_distance(const V& a0, const V& a1, const V& a2, const V& b0, const V& b1, const V& b2) {
  fcl::Vector3d s[3] = {a0, a1, a2}, t[3] = {b0, b1, b2};
  fcl::Vector3d p, q;
  return fcl::detail::TriangleDistanced::triDistance(s, t, p, q);
}

TEST(TriangleDistance, IntersectionAgreesWithCgalExactPredicates) {
  // Random pairs at scales where both outcomes are common; CGAL's Epick do_intersect is exact.
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> coord(-1.0, 1.0);
  int hits = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    V p[6];
    for (V& v : p) v = V(coord(rng), coord(rng), coord(rng));
    const bool expected =
        CGAL::do_intersect(cgal_triangle(p[0], p[1], p[2]), cgal_triangle(p[3], p[4], p[5]));
    ASSERT_EQ(triangles_intersect(p[0], p[1], p[2], p[3], p[4], p[5]), expected) << trial;
    ASSERT_EQ(triangles_intersect(p[3], p[4], p[5], p[0], p[1], p[2]), expected) << trial;
    hits += expected;
  }
  EXPECT_GT(hits, 2000);
  EXPECT_LT(hits, 18000);
}

TEST(TriangleDistance, HandlesCoplanarAndTouchingPairs) {
  const V a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  // Coplanar: overlapping, contained, disjoint, touching at a vertex, sharing an edge.
  EXPECT_TRUE(triangles_intersect(a, b, c, V(0.2, 0.2, 0), V(2, 0.2, 0), V(0.2, 2, 0)));
  EXPECT_TRUE(triangles_intersect(a, b, c, V(0.1, 0.1, 0), V(0.2, 0.1, 0), V(0.1, 0.2, 0)));
  EXPECT_TRUE(triangles_intersect(V(0.1, 0.1, 0), V(0.2, 0.1, 0), V(0.1, 0.2, 0), a, b, c));
  EXPECT_FALSE(triangles_intersect(a, b, c, V(1, 1, 0), V(2, 1, 0), V(1, 2, 0)));
  EXPECT_TRUE(triangles_intersect(a, b, c, V(1, 0, 0), V(2, 0, 0), V(2, 1, 0)));
  EXPECT_TRUE(triangles_intersect(a, b, c, b, c, V(1, 1, 0)));
  // Crossing planes: a vertex touching the face, an edge through the face, a near miss.
  EXPECT_TRUE(triangles_intersect(a, b, c, V(0.25, 0.25, 0), V(0.25, 0.25, 1), V(1, 1, 1)));
  EXPECT_TRUE(triangles_intersect(a, b, c, V(0.2, 0.2, -1), V(0.2, 0.2, 1), V(3, 3, 0)));
  EXPECT_FALSE(triangles_intersect(a, b, c, V(0.25, 0.25, 1e-12), V(0.25, 0.25, 1), V(1, 1, 1)));
  EXPECT_DOUBLE_EQ(
      triangle_squared_distance(a, b, c, V(0.25, 0.25, 0.5), V(0.25, 0.25, 1), V(1, 1, 1)), 0.25);
  // Parallel edges 0.3 apart.
  EXPECT_NEAR(
      std::sqrt(triangle_squared_distance(a, b, c, V(0, -0.3, 0), V(1, -0.3, 0), V(0.5, -1, 0))),
      0.3, 1e-15);
}

TEST(TriangleDistance, DistanceAgreesWithFcl) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> coord(-1.0, 1.0), offset(-3.0, 3.0);
  for (int trial = 0; trial < 20000; ++trial) {
    V p[6];
    const V shift(offset(rng), offset(rng), offset(rng));
    for (int i = 0; i < 6; ++i)
      p[i] = V(coord(rng), coord(rng), coord(rng)) + (i < 3 ? V::Zero() : shift);
    const double ours = std::sqrt(triangle_squared_distance(p[0], p[1], p[2], p[3], p[4], p[5]));
    ASSERT_NEAR(ours, fcl_distance(p[0], p[1], p[2], p[3], p[4], p[5]), 1e-9) << trial;
  }
}

TEST(TriangleDistance, PointAndSegmentPrimitivesMatchHandValues) {
  const V a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);
  EXPECT_DOUBLE_EQ(point_triangle_squared_distance(V(0.5, 0.5, 3), a, b, c), 9.0);
  EXPECT_DOUBLE_EQ(point_triangle_squared_distance(V(-1, -1, 0), a, b, c), 2.0);
  EXPECT_DOUBLE_EQ(point_triangle_squared_distance(V(2, 2, 0), a, b, c), 2.0);
  EXPECT_DOUBLE_EQ(point_triangle_squared_distance(V(1, -2, 0), a, b, c), 4.0);
  EXPECT_DOUBLE_EQ(segment_segment_squared_distance(V(0, 0, 0), V(1, 0, 0), V(0, 1, 1), V(0, 1, 2)),
                   2.0);
  EXPECT_DOUBLE_EQ(
      segment_segment_squared_distance(V(0, 0, 0), V(1, 0, 0), V(0.5, -1, 1), V(0.5, 1, 1)), 1.0);
  // Parallel, overlapping in projection.
  EXPECT_DOUBLE_EQ(segment_segment_squared_distance(V(0, 0, 0), V(2, 0, 0), V(1, 0, 3), V(5, 0, 3)),
                   9.0);
}

}  // namespace
}  // namespace fprm
