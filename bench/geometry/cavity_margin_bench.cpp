// The certificate's margin queries (docs/path-format.md) inside a dense voxel shell: the
// generated cavity family's instance 3 (bench/scenes/generated/README.md, a 3 mm margin, about
// 68k triangles turned by a random rotation, so no face is axis-aligned), asked at its witness's
// waypoints (all valid) for the distance up to caps of 1 and 8 resolutions (the planner's is 8).
// Every plate triangle lies within a few millimetres of many wall faces there, so the trees'
// bounds, not the exact triangle tests, decide the cost. Part of fprm_geometry_bench
// (--benchmark_filter=CavityMargin).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "fprm/geometry/collision_world.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "meshes/generator/scene_families.hpp"

namespace fprm::bench {
namespace {

struct CavityCase {
  CollisionWorld world;
  std::vector<PlateCollisionModel> plates;  // one per sampled witness waypoint
  std::vector<Pose> poses;
  double required = 0.0;
  double resolution = 0.0;
};

const CavityCase& cavity_case() {
  static const CavityCase* result = [] {
    const meshgen::GeneratedScene scene = meshgen::generate_scene("cavity", 3, 0.003);
    std::vector<ObstacleMesh> meshes;
    for (const meshgen::Piece& piece : scene.assembly.pieces) {
      ObstacleMesh& mesh = meshes.emplace_back(ObstacleMesh{piece.name, {}, Pose{}});
      mesh.mesh.vertices.resize(static_cast<Eigen::Index>(piece.mesh.vertices.size()), 3);
      mesh.mesh.faces.resize(static_cast<Eigen::Index>(piece.mesh.triangles.size()), 3);
      for (std::size_t v = 0; v < piece.mesh.vertices.size(); ++v)
        mesh.mesh.vertices.row(static_cast<Eigen::Index>(v)) = piece.mesh.vertices[v].transpose();
      for (std::size_t f = 0; f < piece.mesh.triangles.size(); ++f)
        for (int k = 0; k < 3; ++k)
          mesh.mesh.faces(static_cast<Eigen::Index>(f), k) = piece.mesh.triangles[f][k];
    }
    auto* c = new CavityCase{CollisionWorld(ObstacleAssembly::from_meshes(meshes)), {}, {}};
    // The validator's required midsurface distance without clearance (0.1 mm mesh tolerance).
    c->required = 0.5 * scene.plate.thickness + PlateMeshOptions{}.chordal_tolerance;
    c->resolution = scene.assembly.scene["planner"]["resolution"].get<double>();
    const std::size_t every = std::max<std::size_t>(1, scene.witness.size() / 64);
    for (std::size_t k = 0; k < scene.witness.size(); k += every) {
      const Configuration& w = scene.witness[k];
      c->plates.emplace_back(triangulate_plate(BezierCurve(w.shape), scene.plate.width));
      c->poses.push_back(w.pose);
    }
    return c;
  }();
  return *result;
}

// Arg: the cap in resolutions beyond the required distance.
void BM_CavityMargin(benchmark::State& state) {
  const CavityCase& c = cavity_case();
  const double cap = c.required + static_cast<double>(state.range(0)) * c.resolution;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % c.poses.size();
    benchmark::DoNotOptimize(c.world.clearance_up_to(c.plates[k], c.poses[k], cap));
  }
  state.counters["obstacle_triangles"] = static_cast<double>(c.world.triangle_count());
}

// The validity test of a configuration without a margin (closer_than the required distance).
void BM_CavityCloserThan(benchmark::State& state) {
  const CavityCase& c = cavity_case();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % c.poses.size();
    benchmark::DoNotOptimize(c.world.closer_than(c.plates[k], c.poses[k], c.required));
  }
}

BENCHMARK(BM_CavityMargin)->Arg(1)->Arg(8)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CavityCloserThan)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fprm::bench
