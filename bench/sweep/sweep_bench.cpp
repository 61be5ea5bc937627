// Swept volume of a planned path: wall time and output size of swept_volume (the work of
// `fprm sweep`) for the default alpha and two smaller ones, without and with a 3 mm offset.
// Rows: Google Benchmark; counters triangles, input_triangles, waypoints, margin_mm (certified),
// required_mm, attempts. Run with --benchmark_repetitions=5 --benchmark_report_aggregates_only.
//
// The path: the open scene of tests/apps/plan_command_test.cpp (0.5 m plate bent by 10 %
// end-shortening while moving 0.1 m and turning 0.3 rad), planned once with seed 3 by the fprm
// binary. The bundled pipes scene is not used: the planner does not solve it within 60 s yet.

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fprm/geometry/swept_volume.hpp"
#include "fprm/io/path_file.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

constexpr double kResolution = 0.005;                  // the scene's default, L/100
constexpr double kSheetTolerance = 0.1 * kResolution;  // as apps/sweep_command.cpp

const PathFile& planned_path() {
  static const PathFile path = [] {
    const fs::path directory = fs::temp_directory_path() / "fprm_sweep_bench";
    fs::create_directories(directory);
    const fs::path out = directory / "path.json";
    const std::string command = std::string(FPRM_EXECUTABLE) + " plan " +
                                std::string(FPRM_TEST_DATA_DIR) + "/open_scene/scene.json --out " +
                                out.string() + " --quiet";
    if (std::system(command.c_str()) != 0) throw std::runtime_error("fprm plan failed");
    return read_path_file(out.string());
  }();
  return path;
}

// Args: offset (mm), alpha as a percentage of the default 0.9 margin.
void BM_SweptVolume(benchmark::State& state) {
  const PathFile& path = planned_path();
  std::vector<PlateState> states;
  for (const Configuration& c : path.waypoints) states.push_back({c.shape, c.pose});
  const std::vector<TriangleMesh> sheets = plate_sheets(states, path.plate.width, kSheetTolerance);
  SweepOptions options;
  options.margin = plate_sweep_margin(1e-3 * static_cast<double>(state.range(0)),
                                      path.plate.thickness, kResolution, kSheetTolerance);
  options.alpha = 0.9 * options.margin * static_cast<double>(state.range(1)) / 100;
  SweptVolume swept;
  for (auto _ : state) {
    swept = swept_volume(sheets, options);
    benchmark::DoNotOptimize(swept.mesh.faces.data());
  }
  state.counters["triangles"] = static_cast<double>(swept.mesh.faces.rows());
  state.counters["input_triangles"] = static_cast<double>(swept.input_triangles);
  state.counters["waypoints"] = static_cast<double>(path.waypoints.size());
  state.counters["margin_mm"] = 1e3 * swept.margin;
  state.counters["required_mm"] = 1e3 * options.margin;
  state.counters["attempts"] = swept.attempts;
}
BENCHMARK(BM_SweptVolume)
    ->ArgsProduct({{0, 3}, {100, 70}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace fprm

BENCHMARK_MAIN();
