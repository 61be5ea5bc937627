// The bundled scenes (meshes/pipes, box, slot) are what they promise: every
// obstacle is a closed solid, start and goal are equilibria within the elastic limits and free
// of collision, and the flat plate at the goal pose collides, so the goal needs bending.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "fprm/geometry/collision_world.hpp"
#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/planning/collision_validator.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"
#include "fprm/planning/local_planner.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/plate_moves.hpp"

namespace fprm {
namespace {

struct StrainAndCurvature {
  double max_strain = 0.0;
  double max_curvature = 0.0;
};

// Paper eqs. 1 and 2 on 2001 uniform parameters: the slow obvious evaluation.
StrainAndCurvature strain_and_curvature(const Plate& plate, const ControlPoints& points) {
  const BezierCurve curve(points);
  StrainAndCurvature result;
  for (int j = 0; j <= 2000; ++j) {
    const double u = j / 2000.0;
    const Eigen::Vector2d t = curve.evaluate(u, 1), dt = curve.evaluate(u, 2);
    const double speed = t.norm();
    result.max_strain = std::max(result.max_strain, std::abs(speed - plate.length) / plate.length);
    result.max_curvature = std::max(
        result.max_curvature, std::abs(t.x() * dt.y() - t.y() * dt.x()) / (speed * speed * speed));
  }
  return result;
}

ControlPoints flat(const Plate& plate) {
  ControlPoints points(2, plate.control_points);
  for (int i = 0; i < plate.control_points; ++i)
    points.col(i) << plate.length * i / plate.degree(), 0.0;
  return points;
}

// Smallest distance (m) the goal shape keeps from the obstacles, by design of the generator:
// 30 mm in pipes, 39 mm in box, 26 mm in slot, less a margin for the solved shape's deviation
// from the exact arc.
constexpr double kGoalClearanceFloor = 0.015;

class BundledScene : public ::testing::TestWithParam<const char*> {};

TEST_P(BundledScene, GoalIsReachableOnlyByBending) {
  const Scene scene = read_scene(std::string(FPRM_MESHES_DIR) + "/" + GetParam() + "/scene.json");
  const ObstacleAssembly assembly = ObstacleAssembly::load(scene.obstacles);
  for (const ObstaclePartInfo& part : assembly.parts()) {
    SCOPED_TRACE(part.source);
    EXPECT_TRUE(part.closed());
    EXPECT_EQ(part.self_intersections, 0);
    EXPECT_LT(part.triangles, 100000);
  }
  EXPECT_TRUE(assembly.warnings().empty());
  const CollisionWorld world(assembly);
  const EquilibriumSolver solver(scene.plate);
  const double limit = scene.plate.curvature_limit();

  // Goal: the grasp of a circular arc turning by theta, whose equilibrium is that arc (zero end
  // force); the warm start names that branch. The solved midline stays on the circle of radius
  // L / theta about (0, L / theta) to within the rounding of the grasp in the file.
  ASSERT_TRUE(scene.goal.control_points.has_value());
  const Equilibrium goal = solver.solve(scene.goal.grasp, *scene.goal.control_points);
  EXPECT_TRUE(goal.converged);
  EXPECT_TRUE(goal.stable);
  const double radius = scene.plate.length / scene.goal.grasp.theta;
  const Eigen::Matrix2Xd midline = BezierCurve(goal.control_points).sample(201);
  const double off_circle =
      ((midline.colwise() - Eigen::Vector2d(0.0, radius)).colwise().norm().array() - radius)
          .abs()
          .maxCoeff();
  EXPECT_LT(off_circle, 2e-4 * scene.plate.length);
  const ElasticCheck goal_check =
      check_elastic_limits(scene.plate, scene.goal.grasp, goal.control_points);
  EXPECT_TRUE(goal_check.admissible) << goal_check.reason;
  EXPECT_FALSE(locking_suspected(scene.plate, goal));
  const StrainAndCurvature goal_strain = strain_and_curvature(scene.plate, goal.control_points);
  EXPECT_LT(goal_strain.max_strain, scene.plate.material.yield_strain);
  EXPECT_LT(goal_strain.max_curvature, limit);
  EXPECT_NEAR(goal_strain.max_curvature, 1.0 / radius, 0.01 / radius);
  // The library's check agrees with the slow evaluation above.
  EXPECT_NEAR(goal_check.max_curvature, goal_strain.max_curvature, 1e-3 / radius);
  const TriangleMesh goal_mesh =
      triangulate_plate(BezierCurve(goal.control_points), scene.plate.width);
  EXPECT_FALSE(world.in_collision(goal_mesh, scene.goal.pose));
  EXPECT_GT(world.clearance(goal_mesh, scene.goal.pose), kGoalClearanceFloor);
  EXPECT_TRUE(scene.workspace.contains(scene.goal.pose.translation));

  // The flat plate at the goal pose collides: only a bent plate fits there.
  const TriangleMesh flat_mesh =
      triangulate_plate(BezierCurve(flat(scene.plate)), scene.plate.width);
  EXPECT_TRUE(world.in_collision(flat_mesh, scene.goal.pose));

  // Start: the flat plate, an equilibrium of its grasp, free and inside the workspace.
  const Equilibrium start = solver.solve(scene.start.grasp);
  EXPECT_TRUE(start.converged);
  EXPECT_TRUE(
      check_elastic_limits(scene.plate, scene.start.grasp, start.control_points).admissible);
  EXPECT_LT(strain_and_curvature(scene.plate, start.control_points).max_curvature, limit);
  const TriangleMesh start_mesh =
      triangulate_plate(BezierCurve(start.control_points), scene.plate.width);
  EXPECT_FALSE(world.in_collision(start_mesh, scene.start.pose));
  EXPECT_TRUE(scene.workspace.contains(scene.start.pose.translation));
}

INSTANTIATE_TEST_SUITE_P(Meshes, BundledScene, ::testing::Values("pipes", "box", "slot"));

// Signed volume enclosed by a closed mesh (m^3): positive when its faces are oriented outward.
double signed_volume(const TriangleMesh& mesh) {
  double six_volume = 0.0;
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const Eigen::Vector3d a = mesh.vertices.row(mesh.faces(f, 0)).transpose();
    const Eigen::Vector3d b = mesh.vertices.row(mesh.faces(f, 1)).transpose();
    const Eigen::Vector3d c = mesh.vertices.row(mesh.faces(f, 2)).transpose();
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

double piece_volume(const std::string& file) {
  const ObstacleAssembly piece = ObstacleAssembly::load({ObstaclePart{file, Pose{}}});
  return signed_volume(piece.mesh());
}

TEST(BundledMeshes, PiecesAreOutwardSolidsOfTheDesignedVolume) {
  for (const char* name : {"pipes", "box", "slot"}) {
    const Scene scene = read_scene(std::string(FPRM_MESHES_DIR) + "/" + name + "/scene.json");
    for (const ObstaclePart& part : scene.obstacles)
      EXPECT_GT(piece_volume(part.path), 0.0) << part.path;
  }
  // Hand-computed from the generator's dimensions: outer box minus cavity minus the opening's
  // tunnel through the 10 mm wall. Coordinates are written with 9 digits.
  const std::string meshes = FPRM_MESHES_DIR;
  EXPECT_NEAR(piece_volume(meshes + "/box/box.off"),
              0.48 * 0.18 * 0.29 - 0.46 * 0.16 * 0.27 - 0.01 * 0.12 * 0.08, 1e-9);
  EXPECT_NEAR(piece_volume(meshes + "/slot/wall.off"), 0.01 * 0.6 * 0.7 - 0.01 * 0.11 * 0.37, 1e-9);
  EXPECT_NEAR(piece_volume(meshes + "/slot/chamber.off"),
              0.27 * 0.15 * 0.42 - 0.25 * 0.13 * 0.40 - 0.01 * 0.11 * 0.37, 1e-9);
  EXPECT_NEAR(piece_volume(meshes + "/pipes/bracket_01.off"), 0.48 * 0.015 * 0.48, 1e-9);
  // The straight main pipe, r = 40 mm, 0.7 m long: a polygon inscribed within 0.3 mm of the
  // circle loses about 1 % of the cylinder's volume.
  const double cylinder = std::numbers::pi * 0.04 * 0.04 * 0.7;
  EXPECT_NEAR(piece_volume(meshes + "/pipes/pipe_08.off"), 0.99 * cylinder, 0.005 * cylinder);
}

// Witnesses that the pipes and slot goals connect to free space outside the assembly by a rigid
// motion of the goal shape, checked at steps that move no plate point more than 2 mm (below the
// scenes' resolution L/100 = 5 mm): a planner can solve them.
struct GoalWorld {
  Scene scene;
  CollisionWorld world;
  TriangleMesh goal_mesh;
};

GoalWorld load_goal(const char* name) {
  Scene scene = read_scene(std::string(FPRM_MESHES_DIR) + "/" + name + "/scene.json");
  CollisionWorld world(ObstacleAssembly::load(scene.obstacles));
  const Equilibrium goal =
      EquilibriumSolver(scene.plate).solve(scene.goal.grasp, *scene.goal.control_points);
  TriangleMesh mesh = triangulate_plate(BezierCurve(goal.control_points), scene.plate.width);
  return {std::move(scene), std::move(world), std::move(mesh)};
}

TEST(BundledSceneWitness, PipesGoalRollsOutOfTheChannelAlongItsCircle) {
  // The goal is a quarter circle of radius R = L / (pi/2) about O = t + (0, 0, R) in the x–z
  // plane; turning it about O's y axis slides it along itself, out of the channel's open end.
  const GoalWorld goal = load_goal("pipes");
  const double radius = goal.scene.plate.length / (0.5 * std::numbers::pi);
  const Eigen::Vector3d centre = goal.scene.goal.pose.translation + Eigen::Vector3d(0, 0, radius);
  const double step = 0.002 / (2.0 * radius);
  int free_poses = 0, poses = 0;
  for (double angle = 0.0; angle <= 0.5 * std::numbers::pi + 0.2; angle += step, ++poses) {
    const Pose pose{centre + radius * Eigen::Vector3d(-std::sin(angle), 0, -std::cos(angle)),
                    Eigen::Vector3d(0, angle, 0)};
    free_poses += !goal.world.in_collision(goal.goal_mesh, pose);
  }
  EXPECT_EQ(free_poses, poses);
}

TEST(BundledSceneWitness, SlotGoalSlidesOutThroughTheOpening) {
  const GoalWorld goal = load_goal("slot");
  int free_poses = 0, poses = 0;
  for (double shift = 0.0; shift <= 0.5; shift += 0.002, ++poses) {
    Pose pose = goal.scene.goal.pose;
    pose.translation.x() -= shift;
    free_poses += !goal.world.in_collision(goal.goal_mesh, pose);
  }
  EXPECT_EQ(free_poses, poses);
}

// The box goal U (chord along x under the lid) leaves the box as a fitter would take it out:
// the first edge turns 90 degrees toward the slot level with it while moving 9 cm toward the
// wall and 3 cm down in its own frame, the second edge held; then the plate slides out along
// itself, first edge leading, until no point is inside the box. Every step is a local plan of
// fprm's planner (collision, elastic limits and resolution checked), in the steps its
// one-handed walks and slides take.
TEST(BundledSceneWitness, BoxGoalTurnsItsFirstEdgeToTheSlotAndSlidesOut) {
  const Scene scene = read_scene(std::string(FPRM_MESHES_DIR) + "/box/scene.json");
  const CollisionWorld world(ObstacleAssembly::load(scene.obstacles));
  const CollisionValidator validator(scene.plate, world,
                                     ValidityRules{scene.workspace, scene.clearance, {}});
  const EquilibriumShapeSolver solver(scene.plate);
  PlannerOptions options;
  options.workspace = scene.workspace;
  options.resolution = scene.planner.at("resolution").get<double>();
  const LocalPlanner planner(scene.plate, solver, validator,
                             local_planner_options(resolved(options, scene.plate)));
  Configuration current{scene.goal.grasp, scene.goal.pose,
                        solver.solve(scene.goal.grasp, *scene.goal.control_points).shape};
  ASSERT_TRUE(validator.is_valid(current));
  const auto step_to = [&](const SlideTarget& target) {
    LocalPath path = planner.extend(current, target.grasp, target.pose);
    if (path.success()) current = path.configurations.back();
    return path.success();
  };
  constexpr int kTurnSteps = 60;
  for (int k = 0; k < kTurnSteps; ++k)
    ASSERT_TRUE(step_to(one_handed_target(current, GraspedEdge::first, -0.03 / kTurnSteps,
                                          -0.09 / kTurnSteps, 0.5 * std::numbers::pi / kTurnSteps)))
        << "turn step " << k;
  const double swing = planner_tuning::kSlideSwingFraction * options.resolution;
  const auto inside_box = [&] {
    const Eigen::Matrix2Xd midline = BezierCurve(current.shape).sample(50);
    const Eigen::Isometry3d pose = isometry(current.pose);
    for (Eigen::Index j = 0; j < midline.cols(); ++j)
      if ((pose * Eigen::Vector3d(midline(0, j), 0.0, midline(1, j))).x() > 0.0) return true;
    return false;
  };
  double slid = 0.0;
  while (inside_box() && slid < 1.2 * scene.plate.length) {
    const double step = slide_step_length(scene.plate, current, swing);
    ASSERT_TRUE(step_to(slide_target(scene.plate, current, -step))) << "slid " << slid << " m";
    slid += step;
  }
  EXPECT_FALSE(inside_box());
}

}  // namespace
}  // namespace fprm
