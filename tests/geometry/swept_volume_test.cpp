#include "fprm/geometry/swept_volume.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/geometry/triangle_distance.hpp"

namespace fprm {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

// An independent copy of a TriangleMesh in CGAL's half-edge structure, for CGAL's own checks.
SurfaceMesh to_cgal(const TriangleMesh& mesh) {
  SurfaceMesh out;
  std::vector<SurfaceMesh::Vertex_index> v;
  for (Eigen::Index i = 0; i < mesh.vertices.rows(); ++i)
    v.push_back(
        out.add_vertex(Point(mesh.vertices(i, 0), mesh.vertices(i, 1), mesh.vertices(i, 2))));
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f)
    EXPECT_NE(out.add_face(v[static_cast<std::size_t>(mesh.faces(f, 0))],
                           v[static_cast<std::size_t>(mesh.faces(f, 1))],
                           v[static_cast<std::size_t>(mesh.faces(f, 2))]),
              SurfaceMesh::null_face());
  return out;
}

// A flat plate of length L (along x1) and width W (along x2) in the plane x3 = z.
TriangleMesh flat_plate(double length, double width, double z) {
  ControlPoints points(2, 5);
  for (int i = 0; i < 5; ++i) points.col(i) << length * i / 4.0, 0.0;
  PlateMeshOptions options;
  options.width_segments = 4;
  TriangleMesh mesh = triangulate_plate(BezierCurve(points), width, options);
  mesh.vertices.col(2).array() += z;
  return mesh;
}

// A gently bent plate (sagitta `bend`), rotated about x3 by `angle` and lifted by `z`.
TriangleMesh bent_plate(double length, double width, double bend, double angle, double z) {
  ControlPoints points(2, 5);
  for (int i = 0; i < 5; ++i) points.col(i) << length * i / 4.0, (i == 2 ? bend : 0.0);
  const TriangleMesh local = triangulate_plate(BezierCurve(points), width);
  return transformed(local, Pose{Eigen::Vector3d(0, 0, z), Eigen::Vector3d(0, 0, angle)});
}

// Slow obvious reference for mesh_distance: every pair of faces.
double brute_force_distance(const TriangleMesh& a, const TriangleMesh& b) {
  double best = INFINITY;
  auto v = [](const TriangleMesh& m, Eigen::Index f, int k) -> Eigen::Vector3d {
    return m.vertices.row(m.faces(f, k)).transpose();
  };
  for (Eigen::Index fa = 0; fa < a.faces.rows(); ++fa)
    for (Eigen::Index fb = 0; fb < b.faces.rows(); ++fb)
      best = std::min(best, triangle_squared_distance(v(a, fa, 0), v(a, fa, 1), v(a, fa, 2),
                                                      v(b, fb, 0), v(b, fb, 1), v(b, fb, 2)));
  return std::sqrt(best);
}

TEST(MeshDistance, MatchesBruteForceOnBentRotatedPlates) {
  for (int trial = 0; trial < 6; ++trial) {
    const TriangleMesh a = bent_plate(0.3, 0.05, 0.02, 0.0, 0.0);
    const TriangleMesh b = bent_plate(0.25, 0.04, -0.03 + 0.01 * trial, 0.3 * trial, 0.01 * trial);
    const double expected = brute_force_distance(a, b);
    EXPECT_NEAR(mesh_distance(a, b), expected, 1e-12) << "trial " << trial;
    EXPECT_NEAR(mesh_distance(b, a), expected, 1e-12) << "trial " << trial;
  }
  // Parallel flat plates 7 mm apart: the distance is hand-computable.
  EXPECT_NEAR(mesh_distance(flat_plate(0.2, 0.05, 0.0), flat_plate(0.2, 0.05, 0.007)), 0.007,
              1e-15);
  EXPECT_TRUE(std::isinf(mesh_distance(TriangleMesh{}, flat_plate(0.2, 0.05, 0.0))));
}

// A flat plate L x W lifted through height H in steps below 2 margin: every point of the slab
// [0, L] x [-W/2, W/2] x [-margin, H + margin] is within margin of one of the sheets.
class LiftedPlate : public ::testing::Test {
 protected:
  static constexpr double kLength = 0.3, kWidth = 0.06, kHeight = 0.1, kMargin = 0.004;
  // Wrapped once for the suite: a wrap takes about a second.
  static void SetUpTestSuite() {
    const int steps = 20;  // 5 mm apart, below 2 kMargin
    for (int k = 0; k <= steps; ++k)
      frames.push_back(flat_plate(kLength, kWidth, kHeight * k / steps));
    SweepOptions options;
    options.margin = kMargin;
    swept = swept_volume(frames, options);
  }
  static inline std::vector<TriangleMesh> frames;
  static inline SweptVolume swept;
};

TEST_F(LiftedPlate, IsAClosedManifoldOutwardMeshByCgalsChecks) {
  EXPECT_TRUE(is_closed(swept.mesh));
  const SurfaceMesh cgal = to_cgal(swept.mesh);
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(cgal));
  EXPECT_TRUE(CGAL::is_closed(cgal));
  EXPECT_TRUE(CGAL::Polygon_mesh_processing::is_outward_oriented(cgal));
  EXPECT_EQ(swept.input_triangles, 21 * frames.front().faces.rows());
  // The default alpha certifies in one wrap (swept_volume.cpp's measurements).
  EXPECT_EQ(swept.attempts, 1);
  EXPECT_LE(swept.margin, swept.offset);
}

TEST_F(LiftedPlate, ContainsTheSheetsAndEverythingWithinTheCertifiedMargin) {
  EXPECT_GE(swept.margin, kMargin);
  double least = INFINITY;
  for (const TriangleMesh& frame : frames)
    least = std::min(least, mesh_distance(swept.mesh, frame));
  EXPECT_EQ(swept.margin, least);
  const SurfaceMesh cgal = to_cgal(swept.mesh);
  const CGAL::Side_of_triangle_mesh<SurfaceMesh, Kernel> side(cgal);
  const double reach = 0.999 * kMargin;
  int checked = 0;
  for (const TriangleMesh& frame : frames)
    for (Eigen::Index i = 0; i < frame.vertices.rows(); ++i) {
      const Eigen::Vector3d p = frame.vertices.row(i).transpose();
      // The vertex itself and points `reach` away from it, out of the plate's plane and beyond
      // its corner, where the offset surface is most curved.
      const Eigen::Vector3d corner_out(p.x() <= 0 ? -1 : (p.x() >= kLength ? 1 : 0),
                                       p.y() <= -kWidth / 2 ? -1 : (p.y() >= kWidth / 2 ? 1 : 0),
                                       0.0);
      std::vector<Eigen::Vector3d> probes{p, p + Eigen::Vector3d(0, 0, reach),
                                          p - Eigen::Vector3d(0, 0, reach)};
      if (corner_out.norm() > 0) probes.push_back(p + reach * corner_out.normalized());
      for (const Eigen::Vector3d& q : probes) {
        EXPECT_EQ(side(Point(q.x(), q.y(), q.z())), CGAL::ON_BOUNDED_SIDE) << q.transpose();
        ++checked;
      }
    }
  EXPECT_GT(checked, 21 * 4 * 5);
}

TEST_F(LiftedPlate, VolumeLiesBetweenTheCoveredSlabAndTheGrownBox) {
  const double volume = enclosed_volume(swept.mesh);
  // Lower: the slab of the fixture's comment is inside (points within the margin are).
  EXPECT_GE(volume, kLength * kWidth * (kHeight + 2 * kMargin));
  // Upper: CGAL puts every wrap vertex on the offset surface, so the wrap lies in the motion's
  // box grown by the offset (a 1% allowance for the offset surface's projection tolerance).
  const double grow = 2 * 1.01 * swept.offset;
  EXPECT_LE(volume, (kLength + grow) * (kWidth + grow) * (kHeight + grow));
  Eigen::AlignedBox3d box(Eigen::Vector3d(0, -kWidth / 2, 0),
                          Eigen::Vector3d(kLength, kWidth / 2, kHeight));
  box.min().array() -= 1.01 * swept.offset;
  box.max().array() += 1.01 * swept.offset;
  EXPECT_TRUE(box.contains(bounds(swept.mesh)));
}

TEST(SweptVolume, ShrinksAnAlphaTooLargeToCertifyTheMargin) {
  std::vector<TriangleMesh> frames;
  for (int k = 0; k <= 10; ++k) frames.push_back(bent_plate(0.2, 0.05, 0.02, 0.05 * k, 0.004 * k));
  SweepOptions options;
  options.margin = 0.004;
  options.alpha = 0.024;  // 4 offsets: its faces cut almost down to the input's edges
  const SweptVolume swept = swept_volume(frames, options);
  EXPECT_GT(swept.attempts, 1);
  EXPECT_LT(swept.alpha, options.alpha);
  EXPECT_GE(swept.margin, options.margin);
  double least = INFINITY;
  for (const TriangleMesh& frame : frames)
    least = std::min(least, mesh_distance(swept.mesh, frame));
  EXPECT_EQ(swept.margin, least);
  EXPECT_TRUE(is_closed(swept.mesh));
  EXPECT_GT(enclosed_volume(swept.mesh), 0.0);
}

TEST(PlateSheets, AreTheMidsurfacesPlacedByTheirPoses) {
  ControlPoints straight(2, 5), bent(2, 5);
  for (int i = 0; i < 5; ++i) {
    straight.col(i) << 0.1 * i, 0.0;
    bent.col(i) << 0.1 * i, (i == 2 ? 0.05 : 0.0);
  }
  const Pose lifted{Eigen::Vector3d(0, 0, 0.2), Eigen::Vector3d(0, 0, 0)};
  const std::vector<TriangleMesh> sheets =
      plate_sheets({{straight, lifted}, {bent, Pose{}}}, 0.05, 1e-3);
  ASSERT_EQ(sheets.size(), 2u);
  // Straight: one segment along u, one across the width: two triangles, all at x3 = 0.2.
  EXPECT_EQ(sheets[0].faces.rows(), 2);
  EXPECT_TRUE((sheets[0].vertices.col(2).array() == 0.2).all());
  EXPECT_NEAR(bounds(sheets[0]).sizes().y(), 0.05, 1e-15);
  PlateMeshOptions options;
  options.chordal_tolerance = 1e-3;
  options.width_segments = 1;
  EXPECT_EQ(sheets[1].vertices, triangulate_plate(BezierCurve(bent), 0.05, options).vertices);
}

TEST(PlateSweepMargin, AddsOffsetHalfThicknessHalfResolutionAndMeshing) {
  EXPECT_DOUBLE_EQ(plate_sweep_margin(0.002, 0.0005, 0.006, 0.0006),
                   0.002 + 0.00025 + 0.003 + 0.0006);
}

TEST(SweptVolume, RejectsBadOptionsAndEmptyInput) {
  const std::vector<TriangleMesh> one{flat_plate(0.2, 0.05, 0.0)};
  SweepOptions options;
  options.alpha = 0.01;
  EXPECT_THROW(swept_volume(one, options), InputError);  // margin 0
  options.margin = 0.002;
  options.alpha = NAN;
  EXPECT_THROW(swept_volume(one, options), InputError);
  options.alpha = -0.01;
  EXPECT_THROW(swept_volume(one, options), InputError);
  options.alpha = 0.0;
  EXPECT_THROW(swept_volume({}, options), InputError);
  EXPECT_THROW(swept_volume({TriangleMesh{}}, options), InputError);
}

}  // namespace
}  // namespace fprm
