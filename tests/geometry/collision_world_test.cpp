#include "fprm/geometry/collision_world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <thread>

#include "fprm/geometry/plate_surface.hpp"
#include "fprm/geometry/triangle_distance.hpp"
#include "tests/geometry/test_meshes.hpp"
#include "tests/support/sanitizer_scale.hpp"

namespace fprm {
namespace {

using V = Eigen::Vector3d;

// Independent inside test for convex closed outward meshes: behind every face plane.
bool inside_convex(const TriangleMesh& mesh, const V& p) {
  for (Eigen::Index f = 0; f < mesh.faces.rows(); ++f) {
    const V a = mesh.vertices.row(mesh.faces(f, 0)), b = mesh.vertices.row(mesh.faces(f, 1)),
            c = mesh.vertices.row(mesh.faces(f, 2));
    if ((b - a).cross(c - a).dot(p - a) >= 0) return false;
  }
  return true;
}

struct BruteForce {
  std::vector<TriangleMesh> solids;  // convex, closed
  TriangleMesh all;                  // every obstacle triangle

  // Squared distance over all triangle pairs, 0 inside a solid.
  double squared_clearance(const TriangleMesh& plate) const {
    for (const TriangleMesh& s : solids)
      if (inside_convex(s, plate.vertices.row(0).transpose())) return 0.0;
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < plate.faces.rows(); ++i)
      for (Eigen::Index j = 0; j < all.faces.rows(); ++j)
        best = std::min(best,
                        triangle_squared_distance(plate.vertices.row(plate.faces(i, 0)).transpose(),
                                                  plate.vertices.row(plate.faces(i, 1)).transpose(),
                                                  plate.vertices.row(plate.faces(i, 2)).transpose(),
                                                  all.vertices.row(all.faces(j, 0)).transpose(),
                                                  all.vertices.row(all.faces(j, 1)).transpose(),
                                                  all.vertices.row(all.faces(j, 2)).transpose()));
    return best;
  }
  bool in_collision(const TriangleMesh& plate) const {
    for (const TriangleMesh& s : solids)
      if (inside_convex(s, plate.vertices.row(0).transpose())) return true;
    for (Eigen::Index i = 0; i < plate.faces.rows(); ++i)
      for (Eigen::Index j = 0; j < all.faces.rows(); ++j)
        if (triangles_intersect(plate.vertices.row(plate.faces(i, 0)).transpose(),
                                plate.vertices.row(plate.faces(i, 1)).transpose(),
                                plate.vertices.row(plate.faces(i, 2)).transpose(),
                                all.vertices.row(all.faces(j, 0)).transpose(),
                                all.vertices.row(all.faces(j, 1)).transpose(),
                                all.vertices.row(all.faces(j, 2)).transpose()))
          return true;
    return false;
  }
};

// Adds `part`'s triangles to `all`.
void append(TriangleMesh& all, const TriangleMesh& part) {
  const Eigen::Index v0 = all.vertices.rows(), f0 = all.faces.rows();
  all.vertices.conservativeResize(v0 + part.vertices.rows(), 3);
  all.vertices.bottomRows(part.vertices.rows()) = part.vertices;
  all.faces.conservativeResize(f0 + part.faces.rows(), 3);
  all.faces.bottomRows(part.faces.rows()) = part.faces.array() + static_cast<int>(v0);
}

// A small cluttered scene: a closed box, two tubes at angles, an open floor plane.
struct Scene {
  std::vector<ObstacleMesh> parts;
  BruteForce brute;
};

Scene cluttered_scene() {
  Scene scene;
  Pose tube1, tube2, floor;
  tube1.translation = V(0.3, 0.0, 0.1);
  tube1.rotation = V(0.0, 0.0, 0.4);
  tube2.translation = V(-0.2, 0.1, 0.25);
  tube2.rotation = V(0.7, 0.2, -0.3);
  floor.translation = V(0.0, 0.0, -0.3);
  scene.parts = {{"box", test::box_mesh(V(-0.1, -0.1, -0.1), V(0.05, 0.08, 0.0)), {}},
                 {"tube1", test::cylinder_mesh(0.05, 0.8, 24), tube1},
                 {"tube2", test::cylinder_mesh(0.03, 0.6, 16), tube2},
                 {"floor", test::plane_mesh(2.0, 0.0), floor}};
  TriangleMesh& all = scene.brute.all;
  for (const ObstacleMesh& part : scene.parts) {
    const TriangleMesh placed = transformed(part.mesh, part.pose);
    if (part.name != "floor") scene.brute.solids.push_back(placed);
    append(all, placed);
  }
  return scene;
}

Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> position(-0.35, 0.35), height(-0.32, 0.3),
      angle(-std::numbers::pi, std::numbers::pi);
  std::normal_distribution<double> normal;
  Pose pose;
  // One draw per statement: the order in which a call's arguments are evaluated differs between
  // compilers (GCC and clang), and the poses must not.
  for (int k = 0; k < 2; ++k) pose.translation[k] = position(rng);
  pose.translation[2] = height(rng);
  Eigen::Vector3d axis;
  for (int k = 0; k < 3; ++k) axis[k] = normal(rng);
  pose.rotation = axis.normalized() * std::abs(angle(rng));
  return pose;
}

TEST(CollisionWorld, AgreesWithBruteForceOnRandomPoses) {
  const Scene scene = cluttered_scene();
  const CollisionWorld world(ObstacleAssembly::from_meshes(scene.parts));
  PlateMeshOptions solid;
  solid.solid = true;
  solid.thickness = 0.004;
  solid.chordal_tolerance = 1e-3;
  const BezierCurve curve = test::s_curve(0.3);
  std::mt19937 rng(29);
  int collisions = 0, poses = 0;
  for (const TriangleMesh& local :
       {triangulate_plate(curve, 0.05), triangulate_plate(curve, 0.05, solid),
        triangulate_plate(test::straight_line(0.12), 0.03)}) {
    const PlateCollisionModel model(local);
    for (int trial = 0; trial < test::case_count(100, 15); ++trial, ++poses) {
      const Pose pose = random_pose(rng);
      const TriangleMesh placed = transformed(local, pose);
      const bool expected = scene.brute.in_collision(placed);
      ASSERT_EQ(world.in_collision(model, pose), expected) << trial;
      const double expected_clearance = std::sqrt(scene.brute.squared_clearance(placed));
      const double clearance = world.clearance(model, pose);
      ASSERT_NEAR(clearance, expected_clearance, 1e-9) << trial;
      ASSERT_EQ(clearance == 0.0, expected) << trial;
      for (double d : {0.5 * expected_clearance, 1.5 * expected_clearance + 1e-6})
        ASSERT_EQ(world.closer_than(model, pose, d), expected || expected_clearance < d)
            << trial << " " << d;
      ASSERT_GE(world.ray_clearance(model, pose), clearance) << trial;
      collisions += expected;
    }
  }
  // Both verdicts are well represented, so the agreement means something.
  EXPECT_GT(collisions, poses / 5);
  EXPECT_LT(collisions, poses * 4 / 5);
}

TEST(CollisionWorld, AgreesWithBruteForceOnThePipesAssembly) {
  // The bundled assembly (meshes/pipes, 16 closed non-convex solids): a 0.5 m plate never fits
  // inside one, so the brute force needs no inside test here.
  std::vector<ObstaclePart> parts;
  for (const auto& entry : std::filesystem::directory_iterator(FPRM_MESHES_DIR "/pipes"))
    if (entry.path().extension() == ".off") parts.push_back({entry.path().string(), {}});
  ASSERT_FALSE(parts.empty());
  const ObstacleAssembly assembly = ObstacleAssembly::load(parts);
  const CollisionWorld world(assembly);
  BruteForce brute;
  brute.all = assembly.mesh();
  ControlPoints arc(2, 8);
  for (int i = 0; i < 8; ++i) arc.col(i) << 0.5 * std::sin(i / 7.0), 0.5 * (1 - std::cos(i / 7.0));
  const TriangleMesh local = triangulate_plate(BezierCurve(arc), 0.06);
  const PlateCollisionModel model(local);
  const Eigen::AlignedBox3d region = assembly.bounds();
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int collisions = 0;
  const int pose_count = test::case_count(40, 16);
  for (int trial = 0; trial < pose_count; ++trial) {
    Pose pose = random_pose(rng);
    for (int k = 0; k < 3; ++k)
      pose.translation[k] = region.min()[k] + unit(rng) * region.sizes()[k];
    const TriangleMesh placed = transformed(local, pose);
    const bool expected = brute.in_collision(placed);
    ASSERT_EQ(world.in_collision(model, pose), expected) << trial;
    ASSERT_NEAR(world.clearance(model, pose), std::sqrt(brute.squared_clearance(placed)), 1e-9)
        << trial;
    collisions += expected;
  }
  EXPECT_GT(collisions, pose_count / 5);
  EXPECT_LT(collisions, pose_count * 4 / 5);
}

// A square wall of side `size` at height z, tessellated into cells x cells squares.
TriangleMesh grid_wall(double size, int cells, double z) {
  TriangleMesh mesh;
  mesh.vertices.resize((cells + 1) * (cells + 1), 3);
  for (int i = 0; i <= cells; ++i)
    for (int j = 0; j <= cells; ++j)
      mesh.vertices.row(i * (cells + 1) + j) << size * (double(i) / cells - 0.5),
          size * (double(j) / cells - 0.5), z;
  mesh.faces.resize(2 * cells * cells, 3);
  for (int i = 0, f = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j) {
      const int a = i * (cells + 1) + j, b = a + cells + 1;
      mesh.faces.row(f++) << a, b, b + 1;
      mesh.faces.row(f++) << a, b + 1, a + 1;
    }
  return mesh;
}

TEST(CollisionWorld, AgreesWithBruteForceBetweenDenseTurnedWalls) {
  // A plate a few millimetres from two finely tessellated parallel walls, all turned off the
  // axes: every plate triangle is near many wall triangles, the case where the trees' bounds
  // (axis-aligned and oriented boxes) decide which pairs are tested exactly.
  const Pose turn{V(0.0, 0.0, 0.0), V(0.5, -0.8, 0.3)};
  const std::vector<ObstacleMesh> walls = {{"below", grid_wall(0.3, 30, -0.01), turn},
                                           {"above", grid_wall(0.3, 30, 0.01), turn}};
  const CollisionWorld world(ObstacleAssembly::from_meshes(walls));
  BruteForce brute;
  for (const ObstacleMesh& wall : walls) {
    append(brute.all, transformed(wall.mesh, wall.pose));
  }
  ControlPoints bent(2, 8);
  for (int i = 0; i < 8; ++i) bent.col(i) << 0.02 * i, 0.004 * std::sin(0.5 * i);
  const TriangleMesh local = triangulate_plate(BezierCurve(bent), 0.05);
  const PlateCollisionModel model(local);
  const Eigen::Matrix3d rotation = rotation_matrix(turn.rotation);
  std::mt19937 rng(41);
  std::uniform_real_distribution<double> shift(-0.05, 0.05), lift(-0.008, 0.004), tilt(-0.06, 0.06),
      spin(-3.0, 3.0);
  int collisions = 0;
  const int pose_count = test::case_count(24, 6);
  for (int trial = 0; trial < pose_count; ++trial) {
    // The plate's pose between the walls, then the walls' turn applied to it too.
    const V position(shift(rng) - 0.07, shift(rng), lift(rng));
    const V angles(tilt(rng), tilt(rng), spin(rng));
    const Eigen::Matrix3d between =
        rotation_matrix(V(0.0, 0.0, angles.z())) * rotation_matrix(V(angles.x(), angles.y(), 0.0));
    const Pose pose{rotation * position, rotation_vector(rotation * between)};
    const TriangleMesh placed = transformed(local, pose);
    const bool expected = brute.in_collision(placed);
    const double expected_clearance = std::sqrt(brute.squared_clearance(placed));
    ASSERT_EQ(world.in_collision(model, pose), expected) << trial;
    ASSERT_NEAR(world.clearance(model, pose), expected_clearance, 1e-9) << trial;
    for (double cap : {0.001, 0.003, 0.01})
      ASSERT_NEAR(world.clearance_up_to(model, pose, cap), std::min(cap, expected_clearance), 1e-9)
          << trial << " " << cap;
    for (double d : {0.5 * expected_clearance, expected_clearance + 1e-6})
      ASSERT_EQ(world.closer_than(model, pose, d), expected || expected_clearance < d)
          << trial << " " << d;
    collisions += expected;
  }
  EXPECT_LT(collisions, pose_count / 2);  // most poses are free, so the distances were tested
}

TEST(CollisionWorld, PlateAboveAPlaneIsAtItsHeight) {
  const CollisionWorld world(
      ObstacleAssembly::from_meshes({{"plane", test::plane_mesh(4, 0), {}}}));
  const TriangleMesh plate = triangulate_plate(test::straight_line(0.6), 0.08);
  const PlateCollisionModel model(plate);
  for (double height : {0.3, 0.01, 1e-6}) {
    for (double yaw : {0.0, 0.7, 2.5}) {
      Pose pose;
      pose.translation = V(-0.3, 0.1, height);
      pose.rotation = V(0, 0, yaw);
      EXPECT_FALSE(world.in_collision(model, pose));
      EXPECT_NEAR(world.clearance(model, pose), height, 1e-15);
      EXPECT_NEAR(world.ray_clearance(model, pose), height, 1e-15);
      EXPECT_TRUE(world.closer_than(model, pose, height * 1.001));
      EXPECT_FALSE(world.closer_than(model, pose, height * 0.999));
    }
  }
  // A solid plate of thickness h reaches h/2 below its midline surface.
  PlateMeshOptions solid;
  solid.solid = true;
  solid.thickness = 0.002;
  const PlateCollisionModel slab(triangulate_plate(test::straight_line(0.6), 0.08, solid));
  Pose above;
  above.translation = V(-0.3, 0.0, 0.01);
  EXPECT_NEAR(world.clearance(slab, above), 0.01 - 0.001, 1e-15);
  above.translation.z() = 0.0009;
  EXPECT_TRUE(world.in_collision(slab, above));
  Pose touching;  // lying on the plane: contact counts as collision
  EXPECT_TRUE(world.in_collision(model, touching));
  EXPECT_EQ(world.clearance(model, touching), 0.0);
  Pose tilted;  // one end dips 1 mm below the plane
  tilted.translation = V(-0.3, 0, 0.3);
  tilted.rotation = V(0, std::asin(0.301 / 0.6), 0);
  EXPECT_TRUE(world.in_collision(model, tilted));
}

TEST(CollisionWorld, PlateInsideAClosedBoxCollides) {
  const TriangleMesh box = test::box_mesh(V(-1, -1, -1), V(1, 1, 1));
  const CollisionWorld world(ObstacleAssembly::from_meshes({{"box", box, {}}}));
  const PlateCollisionModel model(triangulate_plate(test::s_curve(0.6), 0.08));
  Pose inside;
  inside.translation = V(-0.3, 0.0, 0.0);
  inside.rotation = V(0.1, 0.2, 0.3);
  EXPECT_TRUE(world.in_collision(model, inside));
  EXPECT_EQ(world.clearance(model, inside), 0.0);
  EXPECT_TRUE(world.closer_than(model, inside, 1e-3));
  EXPECT_GT(world.ray_clearance(model, inside), 0.5);  // rays see the walls: an upper bound
  Pose outside = inside;
  outside.translation = V(-0.3, 0.0, 1.5);
  EXPECT_FALSE(world.in_collision(model, outside));
  // An open box (one wall missing) is a surface: inside it is free.
  TriangleMesh open = box;
  open.faces.conservativeResize(10, 3);
  const CollisionWorld open_world(ObstacleAssembly::from_meshes({{"open", open, {}}}));
  EXPECT_FALSE(open_world.in_collision(model, inside));
  EXPECT_GT(open_world.clearance(model, inside), 0.3);
}

TEST(CollisionWorld, PlateTouchingACylinder) {
  // Tube of radius 0.05 along y with a ring vertex at the top (z = 0.05): the flat plate
  // above it along x1 meets the top edge line first, so the clearance is exactly the gap.
  const double radius = 0.05;
  const CollisionWorld world(
      ObstacleAssembly::from_meshes({{"tube", test::cylinder_mesh(radius, 0.5, 32), {}}}));
  const PlateCollisionModel model(triangulate_plate(test::straight_line(0.6), 0.08));
  for (double gap : {1e-3, 1e-6, -1e-6, -1e-3}) {
    Pose pose;
    pose.translation = V(-0.3, 0.0, radius + gap);
    EXPECT_EQ(world.in_collision(model, pose), gap < 0) << gap;
    EXPECT_NEAR(world.clearance(model, pose), std::max(gap, 0.0), 1e-15) << gap;
  }
  Pose just_above;
  just_above.translation = V(-0.3, 0.0, radius + 1e-6);
  EXPECT_TRUE(world.closer_than(model, just_above, 2e-6));
  EXPECT_FALSE(world.closer_than(model, just_above, 0.5e-6));
}

TEST(CollisionWorld, IsThreadSafeAndCountsCalls) {
  const Scene scene = cluttered_scene();
  CollisionWorld world(ObstacleAssembly::from_meshes(scene.parts));
  const PlateCollisionModel model(triangulate_plate(test::s_curve(0.3), 0.05));
  std::mt19937 rng(31);
  std::vector<Pose> poses;
  for (int i = 0; i < 200; ++i) poses.push_back(random_pose(rng));
  std::vector<char> serial(poses.size());
  std::vector<double> serial_clearance(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    serial[i] = world.in_collision(model, poses[i]);
    serial_clearance[i] = world.clearance(model, poses[i]);
  }
  world.reset_counters();
  constexpr int kThreads = 4;
  std::vector<std::vector<char>> verdicts(kThreads, std::vector<char>(poses.size()));
  std::vector<std::vector<double>> clearances(kThreads, std::vector<double>(poses.size()));
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t i = 0; i < poses.size(); ++i) {
        verdicts[t][i] = world.in_collision(model, poses[i]);
        clearances[t][i] = world.clearance(model, poses[i]);
        world.ray_clearance(model, poses[i]);
      }
    });
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(verdicts[t], serial);
    EXPECT_EQ(clearances[t], serial_clearance);
  }
  const CollisionCounters counters = world.counters();
  EXPECT_EQ(counters.in_collision, kThreads * poses.size());
  EXPECT_EQ(counters.clearance, kThreads * poses.size());
  EXPECT_EQ(counters.ray_clearance, kThreads * poses.size());
  EXPECT_EQ(counters.closer_than, 0u);
}

TEST(CollisionWorld, EmptyAssemblyIsFree) {
  const CollisionWorld world(ObstacleAssembly::from_meshes({}));
  const TriangleMesh plate = triangulate_plate(test::s_curve(0.6), 0.08);
  EXPECT_FALSE(world.in_collision(plate, Pose{}));
  EXPECT_EQ(world.clearance(plate, Pose{}), std::numeric_limits<double>::infinity());
  EXPECT_EQ(world.ray_clearance(plate, Pose{}), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace fprm
