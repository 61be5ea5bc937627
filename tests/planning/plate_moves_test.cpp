#include "fprm/planning/plate_moves.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>
#include <numbers>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"
#include "tests/support/eigen_compare.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

using test::near;

Configuration solved(const Plate& plate, const Grasp& grasp, const Pose& pose) {
  const EquilibriumShapeSolver solver(plate);
  Configuration c;
  c.grasp = grasp;
  c.pose = pose;
  c.shape = solver.solve(grasp).shape;
  return c;
}

TEST(SlideTarget, StraightPlateTranslatesAlongItself) {
  const Plate plate = test::spring_steel_belt();
  Pose pose;
  pose.translation << 0.1, -0.2, 0.3;
  pose.rotation << 0.0, 0.0, 0.7;  // plate x1 axis along (cos 0.7, sin 0.7, 0)
  const Configuration flat = solved(plate, Grasp{0.5, 0.0, 0.0}, pose);
  for (const double d : {0.04, -0.07}) {
    const SlideTarget t = slide_target(plate, flat, d);
    EXPECT_LE(t.grasp.x1, 0.5);  // still admissible: the chord is capped at L
    EXPECT_NEAR(t.grasp.x1, 0.5, 1e-9);
    EXPECT_NEAR(t.grasp.x3, 0.0, 1e-9);
    EXPECT_NEAR(t.grasp.theta, 0.0, 1e-9);
    const Eigen::Vector3d expected =
        pose.translation + d * Eigen::Vector3d(std::cos(0.7), std::sin(0.7), 0.0);
    EXPECT_TRUE(near(t.pose.translation, expected, 1e-5)) << d;
    EXPECT_LT(rotation_distance(t.pose.rotation, pose.rotation), 1e-9);
  }
}

// A quarter circle (end moment only: the equilibrium is the exact arc) slides by rotating about
// its centre with the grasp unchanged.
TEST(SlideTarget, ArcRotatesAboutItsCentre) {
  const Plate plate = test::spring_steel_belt();
  const double radius = plate.length / (std::numbers::pi / 2.0);
  const Configuration arc = solved(plate, Grasp{radius, radius, std::numbers::pi / 2.0}, Pose{});
  const Eigen::Vector3d centre(0.0, 0.0, radius);
  for (const double d : {0.05, -0.05, 0.2}) {
    const SlideTarget t = slide_target(plate, arc, d);
    // The Bezier equilibrium is the arc to the model's accuracy (~1e-4 L), not to rounding.
    EXPECT_NEAR(t.grasp.x1, radius, 2e-4) << d;
    EXPECT_NEAR(t.grasp.x3, radius, 2e-4) << d;
    EXPECT_NEAR(t.grasp.theta, std::numbers::pi / 2.0, 2e-3) << d;
    // Rotation about the centre by d / R; about +x2 the plate's x1 axis turns toward -x3.
    const Eigen::Matrix3d expected_rotation =
        Eigen::AngleAxisd(-d / radius, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d expected_origin = centre + expected_rotation * (-centre);
    EXPECT_TRUE(near(t.pose.translation, expected_origin, 2e-4)) << d;
    EXPECT_NEAR(rotation_distance(t.pose.rotation, rotation_vector(expected_rotation)), 0.0, 2e-3)
        << d;
  }
}

// With a straight lead the trailing edge still moves along the arc, but the leading edge moves
// straight along its tangent: slid by d toward Pn, Pn of a quarter circle (at (R, R), pointing
// along +x3) goes to (R, R + d) and keeps its direction, so the grasp opens.
TEST(SlideTarget, StraightLeadPullsTheLeadingEdgeAlongItsTangent) {
  const Plate plate = test::spring_steel_belt();
  const double radius = plate.length / (std::numbers::pi / 2.0);
  const Configuration arc = solved(plate, Grasp{radius, radius, std::numbers::pi / 2.0}, Pose{});
  const Eigen::Vector3d centre(0.0, 0.0, radius);
  for (const double d : {0.05, 0.2}) {
    const SlideTarget t = slide_target(plate, arc, d, SlideLead::straight);
    const Eigen::Matrix3d first_rotation =
        Eigen::AngleAxisd(-d / radius, Eigen::Vector3d::UnitY()).toRotationMatrix();
    EXPECT_TRUE(near(t.pose.translation, centre + first_rotation * (-centre), 2e-4)) << d;
    const Eigen::Isometry3d pose = isometry(t.pose);
    const Eigen::Vector3d second = pose * Eigen::Vector3d(t.grasp.x1, 0.0, t.grasp.x3);
    EXPECT_TRUE(near(second, Eigen::Vector3d(radius, 0.0, radius + d), 2e-4)) << d;
    const Eigen::Vector3d second_tangent =
        pose.linear() * Eigen::Vector3d(std::cos(t.grasp.theta), 0.0, std::sin(t.grasp.theta));
    EXPECT_TRUE(near(second_tangent, Eigen::Vector3d::UnitZ(), 2e-3)) << d;
    // The circle lead would have kept the grasp; the straight one opens it.
    EXPECT_LT(t.grasp.theta, std::numbers::pi / 2.0 - 0.5 * d / radius) << d;
  }
}

// Largest distance (m) from the slid midline, outside its leading `distance`, to the old track.
double distance_from_track(const Configuration& before, const Configuration& after, double distance,
                           double length) {
  const int samples = 1001;
  const Eigen::Matrix2Xd old_points = BezierCurve(before.shape).sample(samples);
  const Eigen::Matrix2Xd new_points = BezierCurve(after.shape).sample(samples);
  const Eigen::Isometry3d old_pose = isometry(before.pose), new_pose = isometry(after.pose);
  const auto world = [](const Eigen::Isometry3d& pose, const Eigen::Matrix2Xd& p, int j) {
    return Eigen::Vector3d(pose * Eigen::Vector3d(p(0, j), 0.0, p(1, j)));
  };
  double worst = 0.0;
  const int last = static_cast<int>(samples * (1.0 - distance / length)) - 2;
  for (int j = 0; j < last; ++j) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < samples; ++k)
      nearest = std::min(nearest,
                         (world(old_pose, old_points, k) - world(new_pose, new_points, j)).norm());
    worst = std::max(worst, nearest);
  }
  return worst;
}

// A general equilibrium (end loads and moments) slid by 1 cm stays on its track to a fraction
// of a millimetre: the trailing part follows where the plate was, as a part pushed into a
// channel must. Measured 0.28 mm (0.11 mm for 5 mm: the deviation is second order).
TEST(SlideTarget, SlidPlateFollowsItsTrack) {
  const Plate plate = test::spring_steel_belt();
  Pose pose;
  pose.rotation << 0.3, -0.2, 0.1;
  const Configuration bent = solved(plate, Grasp{0.4, 0.05, 0.5}, pose);
  const EquilibriumShapeSolver solver(plate);
  for (const double d : {0.01, 0.005}) {
    const SlideTarget ahead = slide_target(plate, bent, d);
    Configuration moved;
    moved.grasp = ahead.grasp;
    moved.pose = ahead.pose;
    moved.shape = solver.solve(ahead.grasp, bent.shape).shape;
    EXPECT_LT(distance_from_track(bent, moved, d, plate.length), 0.05 * d) << d;
  }
}

// The step is the swing for a flat plate and swing / (1 + L / R) on an arc of radius R.
TEST(SlideStepLength, ShrinksWithTheFirstEdgesCurvature) {
  const Plate plate = test::spring_steel_belt();
  const Configuration flat = solved(plate, Grasp{0.5, 0.0, 0.0}, Pose{});
  EXPECT_NEAR(slide_step_length(plate, flat, 0.01), 0.01, 1e-9);
  const double radius = plate.length / (std::numbers::pi / 2.0);
  const Configuration arc = solved(plate, Grasp{radius, radius, std::numbers::pi / 2.0}, Pose{});
  EXPECT_NEAR(slide_step_length(plate, arc, 0.01), 0.01 / (1.0 + plate.length / radius), 1e-5);
}

// World position of the second grasped edge, (x1, 0, x3) in the plate frame.
Eigen::Vector3d second_edge_in_world(const Grasp& grasp, const Pose& pose) {
  return isometry(pose) * Eigen::Vector3d(grasp.x1, 0.0, grasp.x3);
}

TEST(OneHandedTarget, SecondEdgeMovesTheGraspOnly) {
  Configuration c;
  c.grasp = Grasp{0.5, 0.0, 0.0};
  c.pose.translation << 0.1, 0.2, 0.3;
  c.pose.rotation << 0.0, 0.4, 0.0;
  const SlideTarget t = one_handed_target(c, GraspedEdge::second, -0.1, 0.05, 0.2);
  EXPECT_NEAR(t.grasp.x1, 0.4, 1e-12);
  EXPECT_NEAR(t.grasp.x3, 0.05, 1e-12);
  EXPECT_NEAR(t.grasp.theta, 0.2, 1e-12);
  EXPECT_TRUE(near(t.pose.translation, c.pose.translation, 1e-12));
  EXPECT_LT(rotation_distance(t.pose.rotation, c.pose.rotation), 1e-12);
}

TEST(OneHandedTarget, FirstEdgeMovesWhileTheSecondStaysInTheWorld) {
  Configuration c;
  c.grasp = Grasp{0.5, 0.0, 0.0};
  c.pose.translation << 0.1, 0.2, 0.3;
  c.pose.rotation << 0.2, 0.4, -0.1;
  // Pure push along x1: the chord shortens by 0.1, the frame moves 0.1 along its x1 axis.
  const SlideTarget push = one_handed_target(c, GraspedEdge::first, 0.1, 0.0, 0.0);
  EXPECT_NEAR(push.grasp.x1, 0.4, 1e-12);
  EXPECT_NEAR(push.grasp.x3, 0.0, 1e-12);
  const Eigen::Vector3d x1_axis = rotation_matrix(c.pose.rotation).col(0);
  EXPECT_TRUE(near(push.pose.translation, c.pose.translation + 0.1 * x1_axis, 1e-12));
  // Turn about the first edge by 0.3 rad: the second edge is seen turned back by 0.3.
  const SlideTarget turn = one_handed_target(c, GraspedEdge::first, 0.0, 0.0, 0.3);
  EXPECT_NEAR(turn.grasp.x1, 0.5 * std::cos(0.3), 1e-12);
  EXPECT_NEAR(turn.grasp.x3, -0.5 * std::sin(0.3), 1e-12);
  EXPECT_NEAR(turn.grasp.theta, -0.3, 1e-12);
  for (const SlideTarget& t : {push, turn})
    EXPECT_TRUE(
        near(second_edge_in_world(t.grasp, t.pose), second_edge_in_world(c.grasp, c.pose), 1e-12));
}

}  // namespace
}  // namespace fprm
