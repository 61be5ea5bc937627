#include "fprm/geometry/plate_surface.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fprm/geometry/input_error.hpp"
#include "tests/geometry/test_meshes.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

// Distance from point p to the segment [a, b] in the x1-x3 plane.
double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Largest distance between the true midline and the mesh's chords, sampling each segment's
// parameter range finely (the mesh is ruled along x2, so the midline decides the deviation).
double chordal_deviation(const BezierCurve& curve, const TriangleMesh& mesh, int width_segments) {
  const int row = width_segments + 1;
  const int segments = static_cast<int>(mesh.vertices.rows()) / row - 1;
  double worst = 0.0;
  for (int i = 0; i < segments; ++i) {
    const Eigen::Vector2d a(mesh.vertices(i * row, 0), mesh.vertices(i * row, 2));
    const Eigen::Vector2d b(mesh.vertices((i + 1) * row, 0), mesh.vertices((i + 1) * row, 2));
    for (int k = 0; k <= 64; ++k) {
      const double u = (i + k / 64.0) / segments;
      worst = std::max(worst, segment_distance(curve.evaluate(u), a, b));
    }
  }
  return worst;
}

TEST(PlateSurface, MeetsTheChordalToleranceOnCurvedShapes) {
  const ControlPoints arc = [] {
    // A near-semicircle of radius 0.2 m: strongly bent, like a buckled plate.
    ControlPoints p(2, 8);
    for (int i = 0; i < 8; ++i) {
      const double a = std::numbers::pi * i / 7;
      p.col(i) << 0.2 * std::sin(a), 0.2 * (1 - std::cos(a));
    }
    return p;
  }();
  for (const BezierCurve& curve : {test::s_curve(0.6), BezierCurve(arc)}) {
    for (double tolerance : {1e-3, 1e-4, 1e-5}) {
      PlateMeshOptions options;
      options.chordal_tolerance = tolerance;
      const TriangleMesh mesh = triangulate_plate(curve, 0.08, options);
      const double deviation = chordal_deviation(curve, mesh, options.width_segments);
      EXPECT_LE(deviation, tolerance) << tolerance;
      // The bound is not wastefully loose: halving the segments would break the tolerance or
      // come within a factor 4 of it (deviation scales as 1/segments^2).
      EXPECT_GT(deviation, tolerance / 16) << tolerance;
    }
  }
}

TEST(PlateSurface, SegmentCountFollowsTheSecondDerivativeBound) {
  EXPECT_EQ(plate_length_segments(test::straight_line(0.6), 1e-4), 1);
  // P_i = (i h, c i^2) is the parabola x3(u) = c (n u + n (n - 1) u^2): |B''| = 2 c n (n - 1)
  // everywhere, so the bound is attained: N = ceil(sqrt(84 c / (8 tol))) = ceil(10.25) = 11
  // for c = 1 mm, tol = 0.1 mm, and the deviation is 84 c / (8 N^2) (vertical, x1 = L u).
  ControlPoints p(2, 8);
  for (int i = 0; i < 8; ++i) p.col(i) << 0.1 * i, 1e-3 * i * i;
  const BezierCurve parabola(p);
  EXPECT_EQ(plate_length_segments(parabola, 1e-4), 11);
  const TriangleMesh mesh = triangulate_plate(parabola, 0.08);
  const double deviation = chordal_deviation(parabola, mesh, PlateMeshOptions{}.width_segments);
  EXPECT_LE(deviation, 0.084 / (8 * 121));
  EXPECT_GT(deviation, 0.98 * 0.084 / (8 * 121));  // chord slope <= 0.13: cos >= 0.99
}

TEST(PlateSurface, SheetHasTheGridLayoutAndOrientation) {
  PlateMeshOptions options;
  options.width_segments = 3;
  const double width = 0.08;
  const TriangleMesh mesh = triangulate_plate(test::straight_line(0.6), width, options);
  ASSERT_EQ(mesh.vertices.rows(), 2 * 4);
  ASSERT_EQ(mesh.faces.rows(), 2 * 3);
  EXPECT_TRUE(test::near(mesh.vertices.row(0), Eigen::RowVector3d(0, -width / 2, 0), 1e-15));
  EXPECT_TRUE(test::near(mesh.vertices.row(7), Eigen::RowVector3d(0.6, width / 2, 0), 1e-15));
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0));
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1));
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2));
    EXPECT_GT((b - a).cross(c - a).z(), 0.0);  // flat plate: normals +x3
  }
  EXPECT_FALSE(is_closed(mesh));
}

TEST(PlateSurface, SolidIsClosedOutwardAndHasTheRightVolume) {
  PlateMeshOptions options;
  options.solid = true;
  options.thickness = 0.002;
  const double width = 0.08, length = 0.6;
  const TriangleMesh flat = triangulate_plate(test::straight_line(length), width, options);
  EXPECT_TRUE(is_closed(flat));
  EXPECT_NEAR(enclosed_volume(flat), length * width * options.thickness, 1e-15);
  const BezierCurve curve = test::s_curve(length);
  const TriangleMesh bent = triangulate_plate(curve, width, options);
  EXPECT_TRUE(is_closed(bent));
  // Volume of a thin bent slab = arc length * width * thickness (to chordal accuracy).
  double arc = 0.0;
  const Eigen::Matrix2Xd samples = curve.sample(20001);
  for (int i = 0; i + 1 < samples.cols(); ++i) arc += (samples.col(i + 1) - samples.col(i)).norm();
  EXPECT_NEAR(enclosed_volume(bent) / (arc * width * options.thickness), 1.0, 1e-3);
}

// The polyline plate is the grid over the given rows: its vertices are the points, and a solid's
// sheets lie h/2 along the given normals, closed and of the slab's volume.
TEST(PlateSurface, PolylinePlateMeshesTheGivenRows) {
  const int count = 41;
  const double radius = 0.2, width = 0.08;
  Eigen::Matrix2Xd points(2, count), normals(2, count);
  for (int i = 0; i < count; ++i) {
    const double angle = 0.5 * std::numbers::pi * i / (count - 1);
    points.col(i) << radius * std::sin(angle), radius * (1.0 - std::cos(angle));
    normals.col(i) << -std::sin(angle), std::cos(angle);
  }
  PlateMeshOptions options;
  options.width_segments = 2;
  const TriangleMesh sheet = triangulate_polyline_plate(points, normals, width, options);
  ASSERT_EQ(sheet.vertices.rows(), 3 * count);
  ASSERT_EQ(sheet.faces.rows(), 2 * 2 * (count - 1));
  for (int i = 0; i < count; ++i)
    EXPECT_TRUE(test::near(sheet.vertices.row(3 * i + 1),
                           Eigen::RowVector3d(points(0, i), 0.0, points(1, i)), 1e-15));
  options.solid = true;
  options.thickness = 0.002;
  const TriangleMesh solid = triangulate_polyline_plate(points, normals, width, options);
  EXPECT_TRUE(is_closed(solid));
  double arc = 0.0;
  for (int i = 0; i + 1 < count; ++i) arc += (points.col(i + 1) - points.col(i)).norm();
  EXPECT_NEAR(enclosed_volume(solid) / (arc * width * options.thickness), 1.0, 1e-3);
  EXPECT_TRUE(test::near(solid.vertices.row(0), Eigen::RowVector3d(0, -width / 2, 0.001), 1e-15));
  EXPECT_THROW(triangulate_polyline_plate(points.leftCols(1), normals.leftCols(1), width),
               InputError);
  EXPECT_THROW(triangulate_polyline_plate(points, normals.leftCols(3), width), InputError);
}

TEST(PlateSurface, RejectsBadOptions) {
  const BezierCurve curve = test::s_curve(0.6);
  PlateMeshOptions options;
  EXPECT_THROW(triangulate_plate(curve, 0.0, options), InputError);
  options.chordal_tolerance = 0.0;
  EXPECT_THROW(triangulate_plate(curve, 0.08, options), InputError);
  options.chordal_tolerance = 1e-12;
  EXPECT_THROW(triangulate_plate(curve, 0.08, options), InputError);
  options = {};
  options.width_segments = 0;
  EXPECT_THROW(triangulate_plate(curve, 0.08, options), InputError);
  options = {};
  options.solid = true;
  EXPECT_THROW(triangulate_plate(curve, 0.08, options), InputError);
}

}  // namespace
}  // namespace fprm
