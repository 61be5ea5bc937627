// The margin queries of the motion certificate (docs/path-format.md) in meshes/box: a U-bent
// plate (the goal's shape) at poses around the goal inside the closed box, all valid, each
// asked its distance (clearance_up_to) up to caps of 1 to 8 resolutions (the planner's). Part of
// fprm_geometry_bench (--benchmark_filter=BoxMargin). The box's few large wall triangles are where
// a tree whose leaves mix walls bounds nothing (build_median_tree).

#include <benchmark/benchmark.h>

#include <numbers>
#include <random>
#include <vector>

#include "bench/geometry/bench_cases.hpp"

namespace fprm::bench {
namespace {

// meshes/box/scene.json: plate, goal pose, resolution; the validator's required distance for
// 0.3 mm thickness, no clearance and the default 0.1 mm chordal tolerance.
constexpr double kLength = 0.6, kWidth = 0.08;
constexpr double kRequired = 0.00015 + 0.0001;
constexpr double kResolution = 0.006;

struct MarginCase {
  CollisionWorld world;
  PlateCollisionModel plate;
  std::vector<Pose> poses;
};

const MarginCase& margin_case() {
  static const MarginCase* result = [] {
    auto* c = new MarginCase{
        CollisionWorld(ObstacleAssembly::load({{FPRM_MESHES_DIR "/box/box.off", Pose{}}})),
        PlateCollisionModel(triangulate_plate(arc_shape(kLength, std::numbers::pi), kWidth)),
        {}};
    Pose goal;
    goal.translation = Eigen::Vector3d(0.039, 0.0, 0.2305);
    goal.rotation = Eigen::Vector3d(0.0, 0.5 * std::numbers::pi, 0.0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> shift(-0.03, 0.03), turn(-0.15, 0.15);
    while (c->poses.size() < 200) {
      Pose pose = goal;
      for (int k = 0; k < 3; ++k) {
        pose.translation[k] += shift(rng);
        pose.rotation[k] += turn(rng);
      }
      if (c->world.closer_than(c->plate, pose, kRequired)) continue;
      c->poses.push_back(pose);
    }
    return c;
  }();
  return *result;
}

// Arg: the cap in resolutions beyond the required distance (the planner's is 8).
void BM_BoxMargin(benchmark::State& state) {
  const MarginCase& c = margin_case();
  const double cap = kRequired + static_cast<double>(state.range(0)) * kResolution;
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(c.world.clearance_up_to(c.plate, c.poses[i++ % c.poses.size()], cap));
  state.counters["plate_triangles"] = static_cast<double>(c.plate.mesh().faces.rows());
}

BENCHMARK(BM_BoxMargin)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fprm::bench
