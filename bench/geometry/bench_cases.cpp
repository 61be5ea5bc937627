#include "bench/geometry/bench_cases.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>

#include "fprm/geometry/mesh_reader.hpp"

namespace fprm::bench {

namespace {

// Plate of the pipes scene (meshes/pipes/scene.json): 0.5 m long, 60 mm wide.
constexpr double kLength = 0.5, kWidth = 0.06;
constexpr int kPosesPerVerdict = 256;
constexpr int kShapes = 32;

// Closed tube: `around` sides, `along` rings, capped, along the z axis from 0 to length.
TriangleMesh tube(double radius, double length, int around, int along) {
  TriangleMesh mesh;
  const int rings = along + 1;
  mesh.vertices.resize(rings * around + 2, 3);
  for (int r = 0; r < rings; ++r)
    for (int k = 0; k < around; ++k) {
      const double a = 2 * std::numbers::pi * k / around;
      mesh.vertices.row(r * around + k) << radius * std::cos(a), radius * std::sin(a),
          length * r / along;
    }
  mesh.vertices.row(rings * around) << 0, 0, 0;
  mesh.vertices.row(rings * around + 1) << 0, 0, length;
  mesh.faces.resize(2 * along * around + 2 * around, 3);
  int f = 0;
  for (int r = 0; r < along; ++r)
    for (int k = 0; k < around; ++k) {
      const int a = r * around + k, b = r * around + (k + 1) % around;
      mesh.faces.row(f++) << a, b, b + around;
      mesh.faces.row(f++) << a, b + around, a + around;
    }
  for (int k = 0; k < around; ++k) {
    mesh.faces.row(f++) << rings * around, (k + 1) % around, k;
    mesh.faces.row(f++) << rings * around + 1, along * around + k,
        along * around + (k + 1) % around;
  }
  return mesh;
}

std::vector<ObstacleMesh> synthetic_tubes() {
  // Twelve 64-sided tubes of 32 rings (4,224 triangles each, 50,688 in all), radii 12-40 mm,
  // in a 1 m region, deterministic.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), radius(0.012, 0.04);
  std::vector<ObstacleMesh> meshes;
  for (int i = 0; i < 12; ++i) {
    Pose pose;
    pose.translation = Eigen::Vector3d(0.5 * unit(rng), 0.5 * unit(rng), 0.5 * unit(rng));
    pose.rotation = Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 1.5;
    meshes.push_back({"tube_" + std::to_string(i), tube(radius(rng), 0.8, 64, 32), pose});
    meshes.back().mesh =
        transformed(meshes.back().mesh, Pose{Eigen::Vector3d(0, 0, -0.4), Eigen::Vector3d::Zero()});
  }
  return meshes;
}

std::unique_ptr<BenchCase> make_case(std::string name, std::vector<ObstacleMesh> meshes,
                                     std::vector<ObstaclePart> files) {
  ObstacleAssembly assembly = ObstacleAssembly::from_meshes(meshes);
  CollisionWorld world(assembly);
  auto result = std::unique_ptr<BenchCase>(new BenchCase{std::move(name),
                                                         std::move(meshes),
                                                         std::move(files),
                                                         std::move(assembly),
                                                         std::move(world),
                                                         kWidth,
                                                         arc_shape(kLength, 1.0),
                                                         {},
                                                         {},
                                                         {}});
  for (int s = 0; s < kShapes; ++s)
    result->shapes.push_back(arc_shape(kLength, 0.2 + 1.4 * s / (kShapes - 1)));
  // Poses with the plate's grasped edge inside the assembly's box grown by half a plate, so
  // the plate is among the obstacles: both verdicts are common and neither is trivial.
  Eigen::AlignedBox3d region = result->assembly.bounds();
  region.min().array() -= 0.5 * kLength;
  region.max().array() += 0.5 * kLength;
  const PlateCollisionModel model(triangulate_plate(result->shape, kWidth));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  for (int attempt = 0; attempt < 200000; ++attempt) {
    if (result->free_poses.size() >= kPosesPerVerdict &&
        result->colliding_poses.size() >= kPosesPerVerdict)
      break;
    Pose pose;
    for (int k = 0; k < 3; ++k)
      pose.translation[k] = region.min()[k] + unit(rng) * region.sizes()[k];
    pose.rotation = Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized() *
                    std::numbers::pi * unit(rng);
    // "Free" poses must be near something: within 5 cm, where the trees have work to do.
    if (result->world.in_collision(model, pose)) {
      if (result->colliding_poses.size() < kPosesPerVerdict)
        result->colliding_poses.push_back(pose);
    } else if (result->free_poses.size() < kPosesPerVerdict &&
               result->world.closer_than(model, pose, 0.05)) {
      result->free_poses.push_back(pose);
    }
  }
  result->world.reset_counters();
  return result;
}

}  // namespace

TriangleMesh plate_mesh(const BezierCurve& shape, double width, int resolution) {
  PlateMeshOptions options;
  if (resolution == 1) {
    options.width_segments = 8;
    options.chordal_tolerance = 5e-5;
  }
  return triangulate_plate(shape, width, options);
}

BezierCurve arc_shape(double length, double turning) {
  ControlPoints p(2, 8);
  const double radius = length / turning;
  for (int i = 0; i < 8; ++i) {
    const double a = turning * i / 7;
    p.col(i) << radius * std::sin(a), radius * (1 - std::cos(a));
  }
  return BezierCurve(p);
}

const BenchCase& bench_case(int index) {
  static const std::unique_ptr<BenchCase> pipes = [] {
    std::vector<ObstaclePart> files;
    const std::filesystem::path dir = std::filesystem::path(FPRM_MESHES_DIR) / "pipes";
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".off") files.push_back({entry.path().string(), {}});
    std::sort(files.begin(), files.end(),
              [](const ObstaclePart& a, const ObstaclePart& b) { return a.path < b.path; });
    std::vector<ObstacleMesh> meshes;
    for (const ObstaclePart& part : files)
      meshes.push_back({part.path, read_mesh(part.path), part.pose});
    return make_case("pipes", std::move(meshes), std::move(files));
  }();
  static const std::unique_ptr<BenchCase> tubes = [] {
    return make_case("tubes50k", synthetic_tubes(), {});
  }();
  return index == 0 ? *pipes : *tubes;
}

}  // namespace fprm::bench
