// fprm's own geometry paths: meshing, collision (same shape / new shape, free / colliding),
// clearance, rays, assembly load and world build. Run with --benchmark_format=csv|json.

#include <benchmark/benchmark.h>

#include <utility>

#include "bench/geometry/bench_cases.hpp"

namespace fprm::bench {
namespace {

void label(benchmark::State& state, const BenchCase& c, const TriangleMesh& plate) {
  state.SetLabel(c.name);
  state.counters["obstacle_triangles"] = static_cast<double>(c.assembly.triangle_count());
  state.counters["plate_triangles"] = static_cast<double>(plate.faces.rows());
}

void BM_PlateMeshing(benchmark::State& state) {
  const BenchCase& c = bench_case(0);
  std::size_t i = 0;
  for (auto _ : state) {
    TriangleMesh mesh = triangulate_plate(c.shapes[i++ % c.shapes.size()], c.width);
    benchmark::DoNotOptimize(mesh.vertices.data());
  }
  label(state, c, triangulate_plate(c.shape, c.width));
}

void BM_PlateModel(benchmark::State& state) {  // meshing + the per-shape collision model
  const BenchCase& c = bench_case(0);
  std::size_t i = 0;
  for (auto _ : state) {
    PlateCollisionModel model(triangulate_plate(c.shapes[i++ % c.shapes.size()], c.width));
    benchmark::DoNotOptimize(&model);
  }
}

const std::vector<Pose>& poses(const BenchCase& c, bool colliding) {
  return colliding ? c.colliding_poses : c.free_poses;
}

// Known shape, new pose: the model is built once.
void BM_InCollisionSameShape(benchmark::State& state) {
  const BenchCase& c = bench_case(static_cast<int>(state.range(0)));
  const std::vector<Pose>& set = poses(c, state.range(1) != 0);
  const int resolution = static_cast<int>(state.range(2));
  const PlateCollisionModel model(plate_mesh(c.shape, c.width, resolution));
  std::size_t i = 0, hits = 0;
  for (auto _ : state) hits += c.world.in_collision(model, set[i++ % set.size()]);
  label(state, c, model.mesh());
  state.counters["colliding_fraction"] = static_cast<double>(hits) / state.iterations();
}

// (shape, pose) pairs of one verdict, shapes cycled through the pose pool.
std::vector<std::pair<int, Pose>> shape_pose_pairs(const BenchCase& c, bool colliding,
                                                   int resolution) {
  std::vector<std::pair<int, Pose>> pairs;
  int shape = 0;
  for (const std::vector<Pose>* pool : {&c.free_poses, &c.colliding_poses})
    for (const Pose& pose : *pool) {
      const int s = shape++ % static_cast<int>(c.shapes.size());
      if (c.world.in_collision(plate_mesh(c.shapes[s], c.width, resolution), pose) == colliding)
        pairs.push_back({s, pose});
    }
  return pairs;
}

// New shape: meshing + model + query, every call a different shape.
void BM_InCollisionNewShape(benchmark::State& state) {
  const BenchCase& c = bench_case(static_cast<int>(state.range(0)));
  const int resolution = static_cast<int>(state.range(2));
  const auto pairs = shape_pose_pairs(c, state.range(1) != 0, resolution);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const auto& [s, pose] = pairs[i++ % pairs.size()];
    hits += c.world.in_collision(PlateCollisionModel(plate_mesh(c.shapes[s], c.width, resolution)),
                                 pose);
  }
  label(state, c, plate_mesh(c.shape, c.width, resolution));
  state.counters["colliding_fraction"] = static_cast<double>(hits) / state.iterations();
}

void BM_Clearance(benchmark::State& state) {
  const BenchCase& c = bench_case(static_cast<int>(state.range(0)));
  const PlateCollisionModel model(triangulate_plate(c.shape, c.width));
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(c.world.clearance(model, c.free_poses[i++ % c.free_poses.size()]));
  label(state, c, model.mesh());
}

void BM_CloserThan5mm(benchmark::State& state) {
  const BenchCase& c = bench_case(static_cast<int>(state.range(0)));
  const PlateCollisionModel model(triangulate_plate(c.shape, c.width));
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(
        c.world.closer_than(model, c.free_poses[i++ % c.free_poses.size()], 0.005));
  label(state, c, model.mesh());
}

void BM_RayClearance(benchmark::State& state) {
  const BenchCase& c = bench_case(static_cast<int>(state.range(0)));
  const PlateCollisionModel model(triangulate_plate(c.shape, c.width));
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(c.world.ray_clearance(model, c.free_poses[i++ % c.free_poses.size()]));
  label(state, c, model.mesh());
  state.counters["rays"] = 2.0 * static_cast<double>(model.mesh().vertices.rows());
}

void BM_LoadAssembly(benchmark::State& state) {  // read + validate + analyse the pipes files
  const BenchCase& c = bench_case(0);
  for (auto _ : state) {
    ObstacleAssembly assembly = ObstacleAssembly::load(c.files);
    benchmark::DoNotOptimize(&assembly);
  }
  state.SetLabel(c.name);
}

void BM_AnalyseAssembly(benchmark::State& state) {  // validate + analyse in-memory meshes
  const BenchCase& c = bench_case(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    ObstacleAssembly assembly = ObstacleAssembly::from_meshes(c.meshes);
    benchmark::DoNotOptimize(&assembly);
  }
  state.SetLabel(c.name);
}

void BM_BuildWorld(benchmark::State& state) {  // trees + Embree scene
  const BenchCase& c = bench_case(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    CollisionWorld world(c.assembly);
    benchmark::DoNotOptimize(&world);
  }
  state.SetLabel(c.name);
}

// Args: case (0 pipes, 1 tubes50k), then verdict (0 free, 1 colliding) and plate resolution
// (0 default, 1 ~550 triangles; see plate_mesh) where they apply.
BENCHMARK(BM_PlateMeshing)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PlateModel)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InCollisionSameShape)
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InCollisionNewShape)
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Clearance)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CloserThan5mm)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RayClearance)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_LoadAssembly)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnalyseAssembly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildWorld)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fprm::bench

BENCHMARK_MAIN();
