// Planner benchmark on the analytic slot world of the planner tests: one run per seed, counters
// for the work done (nodes, edges, local plans, equilibria, checks) and the time by phase.
// Run with --benchmark_format=csv (or json) for machine-readable rows.

#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "bench/planning/planner_counters.hpp"
#include "fprm/planning/flexible_prm.hpp"
#include "tests/planning/slot_world.hpp"
#include "tests/planning/toy_shape_solver.hpp"

namespace fprm {
namespace {

void BM_SlotWorld(benchmark::State& state) {
  const auto seed = static_cast<std::uint64_t>(state.range(0));
  const Plate plate = test::test_plate();
  const test::ToyShapeSolver solver(plate);
  const BoxWorld world = test::slot_world();
  const BoxWorldValidator validator(plate, world);
  PlannerOptions options;
  options.seed = seed;
  options.workspace = world.workspace;
  options.rigid = state.range(1) != 0;
  PlannerStats stats;
  bool solved = false;
  for (auto _ : state) {
    FlexiblePrm planner(plate, solver, validator, options);
    planner.set_query(test::slot_start(), test::slot_goal());
    solved = planner.solve(TerminationCondition::after_seconds(60)) == PlannerStatus::solved;
    stats = planner.stats();
    benchmark::DoNotOptimize(planner.path().data());
  }
  state.counters["solved"] = solved;
  bench::report_planner_stats(state, stats);
}

// seed 1..10 × {flexible, rigid}.
BENCHMARK(BM_SlotWorld)
    ->ArgsProduct({benchmark::CreateDenseRange(1, 10, 1), {0, 1}})
    ->ArgNames({"seed", "rigid"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace
}  // namespace fprm

BENCHMARK_MAIN();
