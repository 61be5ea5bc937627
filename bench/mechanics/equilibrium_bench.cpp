// Hot paths of the mechanics for the planner: energy + gradient + Hessian, cold solve, warm solve
// after a local-planner step, and the paper's conjugate gradients on the same problems.
// Spring-steel belt L = 0.5 m, W = 0.06 m, h = 0.5 mm. Run with
//   --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// and compare medians; the "iterations_per_solve" counter is the solver's own count. The *Gauss
// variants use SolveOptions::quadrature = gauss_legendre (8 (n+1) nodes instead of 12 (n+1) + 1).

#include <benchmark/benchmark.h>

#include "mechanics/equilibrium.hpp"

namespace fprm {
namespace {

Plate belt(int control_points) {
  return Plate{0.5, 0.06, 0.0005, *material_preset("spring_steel"), control_points};
}

// Benchmark arguments: (control points, grasp index).
const Grasp kGrasps[] = {{0.4, 0.05, 0.5}, {0.45, 0.0, 0.0}};

SolveOptions options_for(Minimizer method, Quadrature quadrature = Quadrature::simpson) {
  SolveOptions options;
  options.method = method;
  options.quadrature = quadrature;
  return options;
}

void energy_gradient_hessian(benchmark::State& state, Quadrature quadrature) {
  const EquilibriumSolver solver(belt(static_cast<int>(state.range(0))),
                                 options_for(Minimizer::newton, quadrature));
  const Equilibrium e = solver.solve(kGrasps[state.range(1)]);
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.energy().evaluate(e.control_points, &gradient, &hessian));
    benchmark::ClobberMemory();
  }
  state.counters["quadrature_nodes"] = solver.energy().quadrature_nodes();
}

void cold(benchmark::State& state, Minimizer method, Quadrature quadrature = Quadrature::simpson) {
  const EquilibriumSolver solver(belt(static_cast<int>(state.range(0))),
                                 options_for(method, quadrature));
  const Grasp grasp = kGrasps[state.range(1)];
  Equilibrium e;
  for (auto _ : state) {
    e = solver.solve(grasp);
    benchmark::DoNotOptimize(e.energy.bending);
  }
  state.counters["iterations_per_solve"] = e.iterations;
  state.counters["converged"] = e.converged && e.stable;
  state.counters["energy_J"] = e.energy.total();
}

// Warm start from the equilibrium of the previous grasp: plain (the paper's: the previous shape
// as it is) or with the continuation predictor (ours: the previous shape moved along the
// equilibrium's grasp sensitivity). Range 2, when given, multiplies the step (4: 4 mm, 0.04 rad).
void warm(benchmark::State& state, Minimizer method, Quadrature quadrature, bool predictor) {
  const EquilibriumSolver solver(belt(static_cast<int>(state.range(0))),
                                 options_for(method, quadrature));
  const Grasp grasp = kGrasps[state.range(1)];
  const Equilibrium start = solver.solve(grasp);
  // The local planner's step: 1 mm along x1 and 0.01 rad, times the scale.
  const double scale = static_cast<double>(state.range(2));
  const Grasp next{grasp.x1 + 0.001 * scale, grasp.x3, grasp.theta + 0.01 * scale};
  Equilibrium e;
  for (auto _ : state) {
    e = predictor ? solver.solve(next, start.control_points, grasp)
                  : solver.solve(next, start.control_points);
    benchmark::DoNotOptimize(e.energy.bending);
  }
  state.counters["iterations_per_solve"] = e.iterations;
  state.counters["converged"] = e.converged && e.stable;
  state.counters["energy_J"] = e.energy.total();
}

void BM_EnergyGradientHessian(benchmark::State& state) {
  energy_gradient_hessian(state, Quadrature::simpson);
}
void BM_EnergyGradientHessianGauss(benchmark::State& state) {
  energy_gradient_hessian(state, Quadrature::gauss_legendre);
}
void BM_NewtonCold(benchmark::State& state) { cold(state, Minimizer::newton); }
void BM_NewtonWarm(benchmark::State& state) {
  warm(state, Minimizer::newton, Quadrature::simpson, false);
}
void BM_NewtonWarmPredictor(benchmark::State& state) {
  warm(state, Minimizer::newton, Quadrature::simpson, true);
}
void BM_NewtonColdGauss(benchmark::State& state) {
  cold(state, Minimizer::newton, Quadrature::gauss_legendre);
}
void BM_NewtonWarmGauss(benchmark::State& state) {
  warm(state, Minimizer::newton, Quadrature::gauss_legendre, false);
}
void BM_NewtonWarmPredictorGauss(benchmark::State& state) {
  warm(state, Minimizer::newton, Quadrature::gauss_legendre, true);
}
void BM_ConjugateGradientCold(benchmark::State& state) {
  cold(state, Minimizer::conjugate_gradient);
}
void BM_ConjugateGradientWarm(benchmark::State& state) {
  warm(state, Minimizer::conjugate_gradient, Quadrature::simpson, false);
}

void paper_and_reference_counts(benchmark::internal::Benchmark* b) {
  for (const int count : {8, 16})
    for (const int grasp : {0, 1}) b->Args({count, grasp});
  b->Unit(benchmark::kMicrosecond);
}

void paper_counts(benchmark::internal::Benchmark* b) {
  for (const int grasp : {0, 1}) b->Args({8, grasp, 1});
  b->Unit(benchmark::kMicrosecond);
}

// Warm steps: (control points, grasp, step scale).
void warm_steps(benchmark::internal::Benchmark* b) {
  for (const int count : {8, 16})
    for (const int grasp : {0, 1})
      for (const int scale : {1, 4}) b->Args({count, grasp, scale});
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_EnergyGradientHessian)->Apply(paper_and_reference_counts);
BENCHMARK(BM_NewtonCold)->Apply(paper_and_reference_counts);
BENCHMARK(BM_NewtonWarm)->Apply(warm_steps);
BENCHMARK(BM_NewtonWarmPredictor)->Apply(warm_steps);
BENCHMARK(BM_EnergyGradientHessianGauss)->Apply(paper_and_reference_counts);
BENCHMARK(BM_NewtonColdGauss)->Apply(paper_and_reference_counts);
BENCHMARK(BM_NewtonWarmGauss)->Apply(warm_steps);
BENCHMARK(BM_NewtonWarmPredictorGauss)->Apply(warm_steps);
// CG needs thousands of iterations beyond 8 control points (tens of ms to seconds per solve),
// so only the paper's count is timed.
BENCHMARK(BM_ConjugateGradientCold)->Apply(paper_counts);
BENCHMARK(BM_ConjugateGradientWarm)->Apply(paper_counts);

}  // namespace
}  // namespace fprm

BENCHMARK_MAIN();
