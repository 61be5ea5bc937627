// Cost of one reference solve (validation/reference_model.hpp) from its default start, per study
// grasp and segment count. Run with --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true for medians.

#include <benchmark/benchmark.h>

#include "fprm/validation/convergence_study.hpp"

namespace {

void reference_solve(benchmark::State& state) {
  const fprm::Plate plate{0.5, 0.06, 0.0005, *fprm::material_preset("spring_steel"), 5};
  const fprm::StudyGrasp grasp = fprm::study_grasps()[static_cast<size_t>(state.range(0))];
  const int segments = static_cast<int>(state.range(1));
  state.SetLabel(grasp.name);
  int iterations = 0;
  for (auto _ : state) {
    const fprm::ReferenceSolution s =
        fprm::solve_reference(plate, grasp.grasp, {.segments = segments});
    benchmark::DoNotOptimize(s.energy.bending);
    iterations = s.iterations;
  }
  state.counters["newton_iterations"] = iterations;
}

BENCHMARK(reference_solve)
    ->ArgsProduct({{0, 1, 2, 3}, {200, 400, 800}})
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
