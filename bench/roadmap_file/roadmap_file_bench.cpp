// fprm-roadmap write and read time and file size for synthetic roadmaps of the bundled belt
// (16 control points, random doubles of full precision, three edges per node).
// Rows: BM_WriteRoadmap/nodes and BM_ReadRoadmap/nodes with counters bytes and bytes_per_node.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>

#include "fprm/io/roadmap_file.hpp"
#include "fprm/mechanics/material.hpp"

namespace fprm {
namespace {

RoadmapContext belt_context() {
  RoadmapContext context;
  context.plate = Plate{0.5, 0.06, 0.0005, *material_preset("spring_steel"), 16};
  context.obstacles = "0123456789abcdef";
  context.resolution = 0.005;
  context.shape_match_tolerance = 0.0005;
  context.workspace = Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-1), Eigen::Vector3d::Ones());
  context.quadrature = quadrature_description(SolveOptions{}, context.plate.control_points);
  return context;
}

Roadmap random_roadmap(std::size_t nodes, const Plate& plate) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Roadmap roadmap{ConfigurationMetric(plate.length)};
  for (std::size_t i = 0; i < nodes; ++i) {
    RoadmapNode node;
    node.configuration.grasp = Grasp{unit(engine), unit(engine), unit(engine)};
    node.configuration.pose = Pose{Eigen::Vector3d(unit(engine), unit(engine), unit(engine)),
                                   Eigen::Vector3d(unit(engine), unit(engine), unit(engine))};
    node.configuration.shape = ControlPoints(2, plate.control_points);
    for (Eigen::Index k = 0; k < node.configuration.shape.size(); ++k)
      node.configuration.shape.data()[k] = unit(engine);
    node.attempts = 25;
    node.failures = 7;
    roadmap.add_node(std::move(node));
  }
  for (std::size_t i = 1; i < nodes; ++i)
    for (std::size_t j = 0; j < 3; ++j) roadmap.add_edge(i, (i * 7919 + j * 104729) % i);
  return roadmap;
}

std::string bench_file() {
  return (std::filesystem::temp_directory_path() / "fprm_roadmap_bench.json").string();
}

void BM_WriteRoadmap(benchmark::State& state) {
  const RoadmapContext context = belt_context();
  const Roadmap roadmap = random_roadmap(std::size_t(state.range(0)), context.plate);
  for (auto _ : state) write_roadmap_file(bench_file(), context, roadmap, {1, 2});
  const double bytes = double(std::filesystem::file_size(bench_file()));
  state.counters["bytes"] = bytes;
  state.counters["bytes_per_node"] = bytes / double(state.range(0));
}

void BM_ReadRoadmap(benchmark::State& state) {
  const RoadmapContext context = belt_context();
  write_roadmap_file(bench_file(), context,
                     random_roadmap(std::size_t(state.range(0)), context.plate), {1, 2});
  for (auto _ : state) benchmark::DoNotOptimize(read_roadmap_file(bench_file(), context));
  state.counters["bytes"] = double(std::filesystem::file_size(bench_file()));
}

BENCHMARK(BM_WriteRoadmap)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadRoadmap)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace fprm

BENCHMARK_MAIN();
