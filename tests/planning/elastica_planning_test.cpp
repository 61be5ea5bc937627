// The planner's parts with the exact elastica: its equilibria as polylines of one vertex count,
// continued along the branch they are on, slid along like the Bézier midline, and a path of them
// re-checked by validate_elastica_path, which catches a wrong wrench, a coarse midline and a jump
// between branches, and a blend that leaves the elastic limits.

#include <gtest/gtest.h>

#include <numbers>

#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/mechanics/elastica_shape.hpp"
#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/planning/collision_validator.hpp"
#include "fprm/planning/elastica_shape_solver.hpp"
#include "fprm/planning/path_validator.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/plate_moves.hpp"
#include "tests/geometry/test_meshes.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

constexpr double kTolerance = 1e-4;  // the plate mesh's default chordal tolerance

Plate elastica_belt() {
  Plate plate = test::spring_steel_belt();
  plate.model = PlateModel::elastica;
  return plate;
}

// The midline's height at mid-length: the sign tells a buckle up from one down.
double middle_height(const ControlPoints& shape) { return shape(1, shape.cols() / 2); }

TEST(ElasticaPlanning, SolverGivesTheElasticaAsAPolyline) {
  const Plate plate = elastica_belt();
  const ElasticaShapeSolver solver(plate, kTolerance);
  EXPECT_EQ(solver.segments(), 128);
  const Grasp grasp{0.4, 0.05, 0.5};
  const ShapeResult solved = solver.solve(grasp);
  ASSERT_TRUE(solved.admissible);
  ASSERT_EQ(solved.shape.cols(), 129);
  EXPECT_EQ(solved.shape.col(0), Eigen::Vector2d::Zero());
  EXPECT_LT((solved.shape.col(128) - Eigen::Vector2d(0.4, 0.05)).norm(), 1e-9);
  // The planner integrates with 128 RK4 steps (elastica_shape_options), the default 512.
  const ElasticaSolution exact = ElasticaSolver(plate).solve(grasp);
  EXPECT_LT((solved.shape - elastica_shape(exact, 128)).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_NEAR(solver.shape_energy(solved.shape), exact.energy, 0.02 * exact.energy);
  EXPECT_GE(solved.self_distance, plate.thickness);
  // The planner's own wrench of each admissible shape, for the path file; none for other shapes.
  const std::optional<StartWrench> start = solver.start_of(solved.shape);
  ASSERT_TRUE(start.has_value());
  EXPECT_NEAR(start->curvature, exact.curvature[0], 1e-6 * std::abs(exact.curvature[0]));
  EXPECT_LT((start->force - exact.force).norm(), 1e-6 * exact.force.norm());
  ControlPoints other = solved.shape;
  other(1, 64) += 1e-3;
  EXPECT_FALSE(solver.start_of(other).has_value());
  // Beyond full extension there is no equilibrium; a buckle at 0.2 L bends past the limit
  // (about 32 /m at its ends, the limit 24 /m) without crossing itself.
  EXPECT_FALSE(solver.solve(Grasp{0.6, 0.0, 0.0}).admissible);
  EXPECT_FALSE(solver.solve(Grasp{0.1, 0.0, 0.0}).admissible);
}

TEST(ElasticaPlanning, ContinuationStaysOnTheBranchOfItsStart) {
  const Plate plate = elastica_belt();
  const ElasticaShapeSolver solver(plate, kTolerance);
  const Grasp from{0.4, 0.0, 0.0}, to{0.39, 0.0, 0.0};
  const ShapeResult up = solver.solve(from);
  ASSERT_TRUE(up.admissible);
  ASSERT_GT(middle_height(up.shape), 0.0);
  ControlPoints down = up.shape;
  down.row(1) *= -1.0;
  const ShapeResult continued_up = solver.solve(to, up.shape, from);
  const ShapeResult continued_down = solver.solve(to, down, from);
  ASSERT_TRUE(continued_up.admissible && continued_down.admissible);
  EXPECT_GT(middle_height(continued_up.shape), 0.0);
  EXPECT_LT(middle_height(continued_down.shape), 0.0);
  EXPECT_LT((continued_up.shape - solver.solve(to).shape).cwiseAbs().maxCoeff(), 1e-9);
}

// Held taut, the plate has one shape, which no warm start chooses: a straight one (where the
// shooting is singular) gives the cold solution, the limit of the buckle up, and the step to a
// slightly shorter chord from it buckles up.
TEST(ElasticaPlanning, FullExtensionIsSolvedColdWhateverTheWarmStart) {
  const Plate plate = elastica_belt();
  const ElasticaShapeSolver solver(plate, kTolerance);
  const Grasp taut{plate.length, 0.0, 0.0};
  Eigen::Matrix2Xd straight(2, 129);
  straight.row(0) = Eigen::RowVectorXd::LinSpaced(129, 0.0, plate.length);
  straight.row(1).setZero();
  const ShapeResult cold = solver.solve(taut);
  const ShapeResult warm = solver.solve(taut, straight);
  ASSERT_TRUE(cold.admissible);
  EXPECT_TRUE(warm.admissible);
  EXPECT_EQ(warm.shape, cold.shape);
  const Grasp shorter{0.99 * plate.length, 0.0, 0.0};
  const ShapeResult buckled = solver.solve(shorter, warm.shape, taut);
  ASSERT_TRUE(buckled.admissible);
  EXPECT_GT(middle_height(buckled.shape), 0.02);  // (2/pi) sqrt(0.01) L = 0.032 m
}

// A slide along an arc: the elastica's polyline and the Bézier curve of the same arc lead to the
// same new grasp.
TEST(ElasticaPlanning, SlidesFollowThePolylineAsTheBezierCurve) {
  const double k = 3.0, length = 0.5;
  const Grasp arc{std::sin(k * length) / k, (1.0 - std::cos(k * length)) / k, k * length};
  Plate bezier_plate = test::spring_steel_belt();
  Configuration bezier;
  bezier.grasp = arc;
  bezier.shape = EquilibriumSolver(bezier_plate).solve(arc).control_points;
  const Plate plate = elastica_belt();
  Configuration polyline;
  polyline.grasp = arc;
  polyline.shape = ElasticaShapeSolver(plate, kTolerance).solve(arc).shape;
  for (const double distance : {0.02, -0.03}) {
    const SlideTarget a = slide_target(bezier_plate, bezier, distance);
    const SlideTarget b = slide_target(plate, polyline, distance);
    EXPECT_NEAR(a.grasp.x1, b.grasp.x1, 1e-4) << distance;
    EXPECT_NEAR(a.grasp.x3, b.grasp.x3, 1e-4) << distance;
    EXPECT_NEAR(a.grasp.theta, b.grasp.theta, 1e-3) << distance;
    EXPECT_LT((a.pose.translation - b.pose.translation).norm(), 1e-4) << distance;
  }
  EXPECT_NEAR(slide_step_length(plate, polyline, 0.01),
              slide_step_length(bezier_plate, bezier, 0.01), 1e-6);
}

bool mentions(const PathReport& report, std::size_t waypoint, const std::string& words) {
  for (const PathProblem& problem : report.problems)
    if (problem.waypoint == waypoint && problem.what.find(words) != std::string::npos) return true;
  return false;
}

// A buckled belt pushed from x1 = 0.40 to 0.38 in five steps, far above a small cube.
struct PushedBuckle {
  Plate plate = elastica_belt();
  ElasticaShapeSolver solver{plate, kTolerance};
  CollisionWorld world{ObstacleAssembly::from_meshes({ObstacleMesh{
      "cube", test::box_mesh(Eigen::Vector3d::Constant(-0.001), Eigen::Vector3d::Constant(0.001)),
      Pose{}}})};
  CollisionValidator validator{plate, world, [] {
                                 ValidityRules r;
                                 r.workspace = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-2),
                                                                   Eigen::Vector3d::Constant(2));
                                 return r;
                               }()};
  PathRules rules = [] {
    PathRules p;
    p.resolution = 0.005;
    return p;
  }();
  std::vector<Configuration> path;
  std::vector<StartWrench> starts;

  PushedBuckle() {
    const ElasticaSolver exact(plate, elastica_shape_options(plate, 128));
    for (int i = 0; i <= 5; ++i) {
      Configuration c;
      c.grasp = Grasp{0.40 - 0.004 * i, 0.0, 0.0};
      c.pose.translation << 0.0, 0.0, 0.5;
      c.shape = path.empty() ? solver.solve(c.grasp).shape
                             : solver.solve(c.grasp, path.back().shape, path.back().grasp).shape;
      const ElasticaSolution e = exact.solve(c.grasp, c.shape);
      starts.push_back({e.curvature[0], e.force});
      path.push_back(c);
    }
  }

  PathReport validate(const std::vector<Configuration>& waypoints,
                      const std::vector<StartWrench>& wrenches) const {
    return validate(waypoints, wrenches, rules);
  }
  PathReport validate(const std::vector<Configuration>& waypoints,
                      const std::vector<StartWrench>& wrenches, const PathRules& with) const {
    return validate_elastica_path(waypoints, wrenches, waypoints.front(), waypoints.back(), plate,
                                  kTolerance, validator, with);
  }
};

TEST(ElasticaPlanning, ValidatorAcceptsContinuedEquilibria) {
  const PushedBuckle scene;
  const PathReport report = scene.validate(scene.path, scene.starts);
  EXPECT_TRUE(report.valid()) << report.problems.front().what;
  EXPECT_LT(report.largest_equilibrium_drift, 1e-7);  // RK4 at 256 steps against 128
  // Margins are computed up to certificate_cap(resolution), far below the 0.5 m to the cube; the
  // steps' motion takes at most one resolution off them.
  EXPECT_GT(report.certified_clearance,
            certificate_cap(scene.rules.resolution) - scene.rules.resolution);
  EXPECT_GT(report.branch_solves, 0u);
}

// The wrench is only where the shooting starts: a nearby one reaches the same equilibrium, the
// other buckle's does not, and neither makes a moved midline an equilibrium.
TEST(ElasticaPlanning, ValidatorCatchesAMovedMidlineACoarseOneAndAJump) {
  const PushedBuckle scene;
  std::vector<StartWrench> nearby = scene.starts;
  nearby[2].curvature += 0.5;
  EXPECT_TRUE(scene.validate(scene.path, nearby).valid());
  std::vector<StartWrench> other = scene.starts;
  other[2].curvature *= -1.0;
  other[2].force.y() *= -1.0;
  EXPECT_TRUE(mentions(scene.validate(scene.path, other), 2, "is not an equilibrium"));
  std::vector<Configuration> moved = scene.path;
  moved[3].shape(1, 64) += 0.001;
  EXPECT_TRUE(mentions(scene.validate(moved, scene.starts), 3, "is not an equilibrium"));

  // Every 8th vertex: 17 of them are up to 1.6 mm from the curve, more than the 0.1 mm.
  std::vector<Configuration> coarse = scene.path;
  for (Configuration& c : coarse) {
    ControlPoints every_eighth(2, 17);
    for (int j = 0; j <= 16; ++j) every_eighth.col(j) = c.shape.col(8 * j);
    c.shape = every_eighth;
  }
  EXPECT_TRUE(mentions(scene.validate(coarse, scene.starts), 0, "more than the mesh tolerance"));

  // The last waypoint buckled down instead: each equilibrium alone is fine, the step jumps (a
  // resolution of 1 m lets the branch check see it rather than the step's length).
  std::vector<Configuration> jump = scene.path;
  std::vector<StartWrench> jump_starts = scene.starts;
  jump.back().shape.row(1) *= -1.0;
  jump_starts.back().curvature *= -1.0;
  jump_starts.back().force.y() *= -1.0;
  PathRules coarse_steps = scene.rules;
  coarse_steps.resolution = 1.0;
  const PathReport report = scene.validate(jump, jump_starts, coarse_steps);
  EXPECT_FALSE(mentions(report, 5, "equilibrium"));
  EXPECT_TRUE(mentions(report, 4, "does not stay on one equilibrium branch"));
  EXPECT_TRUE(mentions(scene.validate(jump, jump_starts), 4, "more than the resolution"));
}

// Two U-turns of the belt, one bowed up and its mirror image bowed down: each a valid waypoint,
// but between them the vertex-by-vertex blend folds the U flat, its polyline turning by a half
// turn over ever shorter chords, so the step is refused for its blend's curvature (besides its
// length and branch).
TEST(ElasticaPlanning, ValidatorRefusesAStepWhoseBlendLeavesTheElasticLimits) {
  const PushedBuckle scene;
  const ElasticaSolver exact(scene.plate, elastica_shape_options(scene.plate, 128));
  std::vector<Configuration> turns;
  std::vector<StartWrench> starts;
  for (const double side : {1.0, -1.0}) {
    Configuration c;
    c.grasp = Grasp{0.05, side * 0.2, side * std::numbers::pi};
    c.pose.translation << 0.0, 0.0, 0.5;
    const ShapeResult solved = scene.solver.solve(c.grasp);
    ASSERT_TRUE(solved.admissible) << side;
    c.shape = solved.shape;
    const ElasticaSolution e = exact.solve(c.grasp, c.shape);
    starts.push_back({e.curvature[0], e.force});
    turns.push_back(c);
    const PathReport alone = scene.validate({c}, {starts.back()});
    ASSERT_TRUE(alone.valid()) << side << ": " << alone.problems.front().what;
  }
  const PathReport report = scene.validate(turns, starts);
  EXPECT_TRUE(mentions(report, 0, "the step to waypoint 1 may leave the elastic limits"))
      << report.problems.front().what;
  EXPECT_TRUE(mentions(report, 0, "curvature up to"));
}

}  // namespace
}  // namespace fprm
