// Hot paths of the mechanics for the planner, the paper's solver configuration beside ours:
//   paper's: conjugate gradients (BM_ConjugateGradient*), Simpson's rule, plain warm start
//            (the previous shape as it is);
//   ours:    Newton, Gauss–Legendre (the default), predictor warm start (BM_*Predictor*: the
//            previous shape moved along the equilibrium's grasp sensitivity); BM_NewtonWarmPlanner
//            adds the planner's Cholesky stability test (no eigendecomposition), also at 24
//            points. Every warm row repeats one step from one equilibrium, so from the second
//            solve on the predictor finds the gradient and stability factor at its start
//            remembered, as the planner's steps along an edge (each from the result before) do.
//            BM_NewtonWalkPlanner walks a straight grasp path as the local planner does, with
//            the first-order predictor or the second-order one (docs/mechanics.md), per solve.
//   before:  *Composite rows: the Gauss–Legendre rule fprm used before (4 points on each of
//            2 (n+1) equal spans, 8 (n+1) nodes) instead of the default one span of 3 (n+1).
// Every row's label names its configuration. Spring-steel belt L = 0.5 m, W = 0.06 m,
// h = 0.5 mm. Run with
//   --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// and compare medians; "iterations_per_solve" is the solver's own count (chord steps
// included). After the table, rows starting with "ratio," divide CPU-time medians (plain single
// runs without repetitions) of the same problem: CG over Newton (cold, 8 points; the paper's CG
// with Simpson, and CG on the Gauss rule Newton uses), plain over
// predictor warm starts, and the composite rule used before over the default one.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/equilibrium.hpp"

namespace fprm {
namespace {

Plate belt(int control_points) {
  return Plate{0.5, 0.06, 0.0005, *material_preset("spring_steel"), control_points};
}

// Benchmark arguments: (control points, grasp index[, step scale]).
const Grasp kGrasps[] = {{0.4, 0.05, 0.5}, {0.45, 0.0, 0.0}};

SolveOptions options_for(Minimizer method, Quadrature quadrature) {
  SolveOptions options;
  options.method = method;
  options.quadrature = quadrature;
  return options;
}

// The composite Gauss–Legendre rule of the *Composite rows, for `control_points`.
SolveOptions composite(SolveOptions options, int control_points) {
  options.gauss_spans = 2 * control_points;
  options.gauss_points = 4;
  return options;
}

std::string label(const SolveOptions& options, const char* start) {
  const bool newton = options.method == Minimizer::newton;
  const bool simpson = options.quadrature == Quadrature::simpson;
  std::string text = newton ? "Newton" : "CG";
  text += simpson ? ", Simpson" : options.gauss_spans > 1 ? ", Gauss composite" : ", Gauss";
  if (start) text += std::string(", ") + start;
  const bool paper = !newton && simpson;
  const bool before = options.gauss_spans > 1;
  const bool ours = newton && !simpson && !before && (!start || std::string(start) != "plain warm");
  return (paper ? "paper: " : ours ? "ours: " : before ? "before: " : "") + text;
}

void energy_gradient_hessian(benchmark::State& state, const SolveOptions& options) {
  const EquilibriumSolver solver(belt(static_cast<int>(state.range(0))), options);
  const Equilibrium e = solver.solve(kGrasps[state.range(1)]);
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.energy().evaluate(e.control_points, &gradient, &hessian));
    benchmark::ClobberMemory();
  }
  state.counters["quadrature_nodes"] = solver.energy().quadrature_nodes();
  state.SetLabel(label(options, nullptr));
}

void report(benchmark::State& state, const Equilibrium& e) {
  state.counters["iterations_per_solve"] = e.iterations;
  state.counters["converged"] = e.converged && e.stable;
  state.counters["energy_J"] = e.energy.total();
}

void cold(benchmark::State& state, const SolveOptions& options) {
  const EquilibriumSolver solver(belt(static_cast<int>(state.range(0))), options);
  const Grasp grasp = kGrasps[state.range(1)];
  Equilibrium e;
  for (auto _ : state) {
    e = solver.solve(grasp);
    benchmark::DoNotOptimize(e.energy.total());
  }
  report(state, e);
  state.counters["quadrature_nodes"] = solver.energy().quadrature_nodes();
  state.SetLabel(label(options, "cold"));
}

// Warm start from the equilibrium of the previous grasp, plain or with the continuation
// predictor, after the local planner's step of 1 mm along x1 and 0.01 rad times range 2 (4: a
// 4 mm, 0.04 rad step, which moves the belt's points by up to ~6 mm).
void warm(benchmark::State& state, const SolveOptions& options, bool predictor, const char* start) {
  const EquilibriumSolver solver(belt(static_cast<int>(state.range(0))), options);
  const Grasp grasp = kGrasps[state.range(1)];
  const Equilibrium from = solver.solve(grasp);
  const double scale = static_cast<double>(state.range(2));
  const Grasp next{grasp.x1 + 0.001 * scale, grasp.x3, grasp.theta + 0.01 * scale};
  Equilibrium e;
  for (auto _ : state) {
    e = predictor ? solver.solve(next, from.control_points, grasp)
                  : solver.solve(next, from.control_points);
    benchmark::DoNotOptimize(e.energy.total());
  }
  report(state, e);
  state.counters["quadrature_nodes"] = solver.energy().quadrature_nodes();
  state.SetLabel(label(options, start));
}

void warm(benchmark::State& state, Minimizer method, Quadrature quadrature, bool predictor) {
  warm(state, options_for(method, quadrature), predictor,
       predictor ? "predictor warm" : "plain warm");
}

// The planner's configuration (EquilibriumShapeSolver): the predictor warm start with the
// Cholesky stability test instead of the eigendecomposition.
SolveOptions planner_options() {
  SolveOptions options = options_for(Minimizer::newton, Quadrature::gauss_legendre);
  options.compute_min_eigenvalue = false;
  return options;
}

// Along a straight grasp path of 16 equal planner steps (1 mm less x1 and 0.01 rad more theta,
// times range 2, from the grasp), as the local planner walks it: each solve continues from the
// one just solved, with (range 3 = 1) or without the one before that for the second-order
// predictor (the first step has none). Reported per solve.
void walk(benchmark::State& state) {
  const EquilibriumSolver solver(belt(static_cast<int>(state.range(0))), planner_options());
  const Grasp grasp = kGrasps[state.range(1)];
  const double scale = static_cast<double>(state.range(2));
  const bool second_order = state.range(3) == 1;
  constexpr int kSteps = 16;
  std::vector<Grasp> grasps;
  for (int k = 0; k <= kSteps; ++k)
    grasps.push_back({grasp.x1 - 0.001 * scale * k, grasp.x3, grasp.theta + 0.01 * scale * k});
  const Equilibrium start = solver.solve(grasps[0]);
  std::vector<Equilibrium> path(kSteps + 1);
  double iterations = 0.0, solves = 0.0;
  bool admissible = true;
  for (auto _ : state) {
    path[0] = start;
    for (int k = 1; k <= kSteps; ++k) {
      const ControlPoints& from = path[k - 1].control_points;
      path[k] = second_order && k >= 2 ? solver.solve(grasps[k], from, grasps[k - 1],
                                                      {path[k - 2].control_points, grasps[k - 2]})
                                       : solver.solve(grasps[k], from, grasps[k - 1]);
      iterations += path[k].iterations;
      admissible = admissible && path[k].converged && path[k].stable;
    }
    solves += kSteps;
    benchmark::DoNotOptimize(path[kSteps].energy.total());
  }
  state.counters["us_per_solve"] =
      benchmark::Counter(1e-6 * solves, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["iterations_per_solve"] = iterations / std::max(solves, 1.0);
  state.counters["converged"] = admissible;
  state.counters["quadrature_nodes"] = solver.energy().quadrature_nodes();
  state.SetLabel(second_order ? "ours: the planner's along a path, second-order predictor"
                              : "ours: the planner's along a path, first-order predictor");
}

int count_of(const benchmark::State& state) { return static_cast<int>(state.range(0)); }

void BM_EnergyGradientHessian(benchmark::State& state) {
  energy_gradient_hessian(state, options_for(Minimizer::newton, Quadrature::simpson));
}
void BM_EnergyGradientHessianGauss(benchmark::State& state) {
  energy_gradient_hessian(state, options_for(Minimizer::newton, Quadrature::gauss_legendre));
}
void BM_EnergyGradientHessianGaussComposite(benchmark::State& state) {
  energy_gradient_hessian(
      state,
      composite(options_for(Minimizer::newton, Quadrature::gauss_legendre), count_of(state)));
}
void BM_NewtonCold(benchmark::State& state) {
  cold(state, options_for(Minimizer::newton, Quadrature::simpson));
}
void BM_NewtonColdGauss(benchmark::State& state) {
  cold(state, options_for(Minimizer::newton, Quadrature::gauss_legendre));
}
void BM_NewtonColdGaussComposite(benchmark::State& state) {
  cold(state,
       composite(options_for(Minimizer::newton, Quadrature::gauss_legendre), count_of(state)));
}
void BM_ConjugateGradientCold(benchmark::State& state) {
  cold(state, options_for(Minimizer::conjugate_gradient, Quadrature::simpson));
}
// CG on Newton's default rule: the comparison rule for rule.
void BM_ConjugateGradientColdGauss(benchmark::State& state) {
  cold(state, options_for(Minimizer::conjugate_gradient, Quadrature::gauss_legendre));
}
void BM_NewtonWarm(benchmark::State& state) {
  warm(state, Minimizer::newton, Quadrature::simpson, false);
}
void BM_NewtonWarmPredictor(benchmark::State& state) {
  warm(state, Minimizer::newton, Quadrature::simpson, true);
}
void BM_NewtonWarmGauss(benchmark::State& state) {
  warm(state, Minimizer::newton, Quadrature::gauss_legendre, false);
}
void BM_NewtonWarmPredictorGauss(benchmark::State& state) {
  warm(state, Minimizer::newton, Quadrature::gauss_legendre, true);
}
void BM_NewtonWarmPlanner(benchmark::State& state) {
  warm(state, planner_options(), true, "predictor warm, Cholesky test (the planner's)");
}
void BM_NewtonWarmPlannerComposite(benchmark::State& state) {
  warm(state, composite(planner_options(), count_of(state)), true,
       "predictor warm, Cholesky test (the planner's)");
}
void BM_NewtonWalkPlanner(benchmark::State& state) { walk(state); }
void BM_ConjugateGradientWarm(benchmark::State& state) {
  warm(state, Minimizer::conjugate_gradient, Quadrature::simpson, false);
}

// The exact elastica (512 RK4 steps, docs/mechanics.md) on the same belt and grasps, range(0) the
// grasp: cold is ElasticaSolver::solve(grasp) (its starts in order until a stable, uncrossed
// equilibrium), warm shoots from the previous equilibrium's wrench after the warm() step of
// range(1).
void BM_ElasticaCold(benchmark::State& state) {
  const ElasticaSolver solver(belt(16));
  const Grasp grasp = kGrasps[state.range(0)];
  ElasticaSolution e;
  for (auto _ : state) {
    e = solver.solve(grasp);
    benchmark::DoNotOptimize(e.energy);
  }
  state.counters["iterations_per_solve"] = e.iterations;
  state.counters["converged"] = e.converged && e.stable;
  state.counters["energy_J"] = e.energy;
  state.SetLabel("exact elastica, cold");
}

void BM_ElasticaWarm(benchmark::State& state) {
  const ElasticaSolver solver(belt(16));
  const Grasp grasp = kGrasps[state.range(0)];
  const ElasticaSolution from = solver.solve(grasp);
  const double scale = static_cast<double>(state.range(1));
  const Grasp next{grasp.x1 + 0.001 * scale, grasp.x3, grasp.theta + 0.01 * scale};
  ElasticaSolution e;
  for (auto _ : state) {
    e = solver.solve(next, from.curvature[0], from.force);
    benchmark::DoNotOptimize(e.energy);
  }
  state.counters["iterations_per_solve"] = e.iterations;
  state.counters["converged"] = e.converged && e.stable;
  state.counters["energy_J"] = e.energy;
  state.SetLabel("exact elastica, warm (previous wrench)");
}

void elastica_grasps(benchmark::internal::Benchmark* b) {
  for (const int grasp : {0, 1}) b->Args({grasp});
  b->Unit(benchmark::kMicrosecond);
}

void elastica_steps(benchmark::internal::Benchmark* b) {
  for (const int grasp : {0, 1})
    for (const int scale : {1, 4}) b->Args({grasp, scale});
  b->Unit(benchmark::kMicrosecond);
}

void paper_and_reference_counts(benchmark::internal::Benchmark* b) {
  for (const int count : {8, 16})
    for (const int grasp : {0, 1}) b->Args({count, grasp});
  b->Unit(benchmark::kMicrosecond);
}

void paper_counts(benchmark::internal::Benchmark* b) {
  for (const int grasp : {0, 1}) b->Args({8, grasp});
  b->Unit(benchmark::kMicrosecond);
}

// Warm steps: (control points, grasp, step scale).
void warm_steps(benchmark::internal::Benchmark* b) {
  for (const int count : {8, 16})
    for (const int grasp : {0, 1})
      for (const int scale : {1, 4}) b->Args({count, grasp, scale});
  b->Unit(benchmark::kMicrosecond);
}

// The planner's rows: also at 24 control points.
void planner_warm_steps(benchmark::internal::Benchmark* b) {
  warm_steps(b);
  for (const int grasp : {0, 1})
    for (const int scale : {1, 4}) b->Args({24, grasp, scale});
}

// Walks: the planner's rows, each without and with the second-order predictor.
void walk_steps(benchmark::internal::Benchmark* b) {
  for (const int count : {8, 16, 24})
    for (const int grasp : {0, 1})
      for (const int scale : {1, 4})
        for (const int second_order : {0, 1}) b->Args({count, grasp, scale, second_order});
  b->Unit(benchmark::kMicrosecond);
}

void paper_warm_steps(benchmark::internal::Benchmark* b) {
  for (const int grasp : {0, 1}) b->Args({8, grasp, 1});
  b->Unit(benchmark::kMicrosecond);
}

BENCHMARK(BM_EnergyGradientHessian)->Apply(paper_and_reference_counts);
BENCHMARK(BM_EnergyGradientHessianGauss)->Apply(paper_and_reference_counts);
BENCHMARK(BM_EnergyGradientHessianGaussComposite)->Apply(paper_and_reference_counts);
BENCHMARK(BM_NewtonCold)->Apply(paper_and_reference_counts);
BENCHMARK(BM_NewtonColdGauss)->Apply(paper_and_reference_counts);
BENCHMARK(BM_NewtonColdGaussComposite)->Apply(paper_and_reference_counts);
BENCHMARK(BM_NewtonWarm)->Apply(warm_steps);
BENCHMARK(BM_NewtonWarmPredictor)->Apply(warm_steps);
BENCHMARK(BM_NewtonWarmGauss)->Apply(warm_steps);
BENCHMARK(BM_NewtonWarmPredictorGauss)->Apply(warm_steps);
BENCHMARK(BM_NewtonWarmPlanner)->Apply(planner_warm_steps);
BENCHMARK(BM_NewtonWarmPlannerComposite)->Apply(warm_steps);
BENCHMARK(BM_NewtonWalkPlanner)->Apply(walk_steps);
// CG needs thousands of iterations beyond 8 control points (tens of ms to seconds per solve),
// so only the paper's count is timed.
BENCHMARK(BM_ConjugateGradientCold)->Apply(paper_counts);
BENCHMARK(BM_ConjugateGradientColdGauss)->Apply(paper_counts);
BENCHMARK(BM_ConjugateGradientWarm)->Apply(paper_warm_steps);
BENCHMARK(BM_ElasticaCold)->Apply(elastica_grasps);
BENCHMARK(BM_ElasticaWarm)->Apply(elastica_steps);

// The console table plus, at the end, the ratio rows of the header comment.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  // Colours only on a terminal; key=value counters as the default reporter prints them.
  RatioReporter() : ConsoleReporter(isatty(STDOUT_FILENO) ? OO_Color : OO_None) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const std::string name = run.run_name.str();
      if (run.aggregate_name == "median" || (run.aggregate_name.empty() && !cpu_.count(name)))
        cpu_[name] = run.GetAdjustedCPUTime();
    }
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("ratio,numerator,denominator,cpu_ratio\n");
    for (const char* grasp : {"0", "1"}) {
      const std::string cg = std::string("BM_ConjugateGradientCold/8/") + grasp;
      ratio(cg, std::string("BM_NewtonCold/8/") + grasp);
      ratio(cg, std::string("BM_NewtonColdGauss/8/") + grasp);
      ratio(std::string("BM_ConjugateGradientColdGauss/8/") + grasp,
            std::string("BM_NewtonColdGauss/8/") + grasp);
      for (const char* count : {"/8/", "/16/"})
        ratio(std::string("BM_NewtonColdGaussComposite") + count + grasp,
              std::string("BM_NewtonColdGauss") + count + grasp);
      const std::string cg_warm = std::string("BM_ConjugateGradientWarm/8/") + grasp + "/1";
      ratio(cg_warm, std::string("BM_NewtonWarmPredictorGauss/8/") + grasp + "/1");
      ratio(cg_warm, std::string("BM_NewtonWarmPlanner/8/") + grasp + "/1");
    }
    for (const char* count : {"8", "16"})
      for (const char* grasp : {"0", "1"})
        for (const char* scale : {"1", "4"}) {
          const std::string args = std::string("/") + count + "/" + grasp + "/" + scale;
          ratio("BM_NewtonWarm" + args, "BM_NewtonWarmPredictor" + args);
          ratio("BM_NewtonWarmGauss" + args, "BM_NewtonWarmPredictorGauss" + args);
          ratio("BM_NewtonWarm" + args, "BM_NewtonWarmPredictorGauss" + args);
          ratio("BM_NewtonWarm" + args, "BM_NewtonWarmPlanner" + args);
          ratio("BM_NewtonWarmPlannerComposite" + args, "BM_NewtonWarmPlanner" + args);
        }
  }

 private:
  void ratio(const std::string& numerator, const std::string& denominator) const {
    const auto a = cpu_.find(numerator), b = cpu_.find(denominator);
    if (a == cpu_.end() || b == cpu_.end() || b->second <= 0.0) return;  // filtered out
    std::printf("ratio,%s,%s,%.2f\n", numerator.c_str(), denominator.c_str(),
                a->second / b->second);
  }

  std::map<std::string, double> cpu_;
};

}  // namespace
}  // namespace fprm

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  fprm::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
