// The two mechanical models on the grasps a planned path visits (docs/mechanics.md, "Choosing
// the model"): how many equilibria per second of CPU each solves there, cold and warm, and how
// far their shapes are apart.
//   bezier:   the planner's EquilibriumShapeSolver (its default options), warm steps by
//             predictor-corrector continuation from the previous grasp's equilibrium;
//   elastica: ElasticaSolver, warm steps by shooting from the previous equilibrium's start
//             curvature and force.
// For each path file (arguments; written by fprm plan on a bundled scene) the grasps of its
// waypoints, consecutive repeats dropped, are solved in order, `kRepetitions` times; rows
//   run,path,model,mode,repetition,solves,admissible,cpu_s,solves_per_s
// (each solve judged in its model as the planner judges it: converged, stable, within the elastic
// limits and free of self-contact; the judgement is part of the time)
// then the medians
//   median,path,model,mode,solves_per_s
// and the largest distance between the two models' default (cold) equilibria, compared at equal
// fractions of arc length, over the path's grasps (warm steps may leave the flat start, a
// bifurcation, on different branches in the two models)
//   shape,path,grasps,largest_difference_m
// Single-threaded; CPU time of the process (std::clock).

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <exception>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fprm/io/path_file.hpp"
#include "fprm/mechanics/arc_length_resampling.hpp"
#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"

namespace fprm {
namespace {

constexpr int kRepetitions = 3;
// Bézier midline samples before resampling at the elastica's nodes: far finer than its shape.
constexpr int kBezierSamples = 4097;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

std::vector<Grasp> visited_grasps(const PathFile& path) {
  std::vector<Grasp> grasps;
  for (const Configuration& waypoint : path.waypoints) {
    const Grasp& g = waypoint.grasp;
    if (grasps.empty() || grasps.back().x1 != g.x1 || grasps.back().x3 != g.x3 ||
        grasps.back().theta != g.theta)
      grasps.push_back(g);
  }
  return grasps;
}

struct Tally {
  int solves = 0, admissible = 0;
  double cpu_s = 0.0;
};

// One model solving grasp i of the path, warm from its own previous result or cold; returns
// whether the result is admissible and, when `midline` is given, puts its midline there.
using Step = std::function<bool(std::size_t i, bool warm, Eigen::Matrix2Xd* midline)>;

Step bezier_step(const Plate& plate, const std::vector<Grasp>& grasps) {
  auto solver = std::make_shared<EquilibriumShapeSolver>(plate);
  auto previous = std::make_shared<ShapeResult>();
  return [solver, previous, &grasps](std::size_t i, bool warm, Eigen::Matrix2Xd* midline) {
    *previous =
        warm ? solver->solve(grasps[i], previous->shape, grasps[i - 1]) : solver->solve(grasps[i]);
    if (midline) *midline = sample_bezier(previous->shape, kBezierSamples);
    return previous->admissible;
  };
}

Step elastica_step(const Plate& plate, const std::vector<Grasp>& grasps) {
  auto solver = std::make_shared<ElasticaSolver>(plate);
  auto previous = std::make_shared<ElasticaSolution>();
  return [solver, previous, &grasps](std::size_t i, bool warm, Eigen::Matrix2Xd* midline) {
    const ElasticaSolution& last = *previous;
    *previous = warm && last.converged ? solver->solve(grasps[i], last.curvature[0], last.force)
                                       : solver->solve(grasps[i]);
    if (midline) *midline = previous->nodes;
    return previous->converged && previous->stable &&
           check_elastica_limits(solver->plate(), *previous).admissible;
  };
}

// The grasps solved in order by `step`; `midlines` gets the results' midlines.
Tally run(const std::vector<Grasp>& grasps, bool warm, const Step& step,
          std::vector<Eigen::Matrix2Xd>* midlines) {
  Tally tally;
  const std::clock_t started = std::clock();
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    Eigen::Matrix2Xd midline;
    ++tally.solves;
    tally.admissible += step(i, warm && i > 0, midlines ? &midline : nullptr);
    if (midlines) midlines->push_back(std::move(midline));
  }
  tally.cpu_s = double(std::clock() - started) / CLOCKS_PER_SEC;
  return tally;
}

void bench_path(const std::string& file) {
  const PathFile path = read_path_file(file);
  const std::vector<Grasp> grasps = visited_grasps(path);
  for (const char* model : {"bezier", "elastica"}) {
    for (const bool warm : {false, true}) {
      const char* mode = warm ? "warm" : "cold";
      std::vector<double> rates;
      for (int r = 0; r < kRepetitions; ++r) {
        const Step step = std::string(model) == "bezier" ? bezier_step(path.plate, grasps)
                                                         : elastica_step(path.plate, grasps);
        const Tally t = run(grasps, warm, step, nullptr);
        rates.push_back(t.solves / t.cpu_s);
        std::printf("run,%s,%s,%s,%d,%d,%d,%.4f,%.1f\n", file.c_str(), model, mode, r, t.solves,
                    t.admissible, t.cpu_s, rates.back());
      }
      std::printf("median,%s,%s,%s,%.1f\n", file.c_str(), model, mode, median(rates));
    }
  }
  std::vector<Eigen::Matrix2Xd> bezier, elastica;
  run(grasps, false, bezier_step(path.plate, grasps), &bezier);
  run(grasps, false, elastica_step(path.plate, grasps), &elastica);
  double largest = 0.0;
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const Eigen::Matrix2Xd& exact = elastica[i];
    const Eigen::Matrix2Xd model = resample_by_arc_length(bezier[i], int(exact.cols()) - 1);
    largest = std::max(largest, (model - exact).colwise().norm().maxCoeff());
  }
  std::printf("shape,%s,%zu,%.3g\n", file.c_str(), grasps.size(), largest);
}

}  // namespace
}  // namespace fprm

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: fprm_model_path_bench PATH.json...\n");
    return 2;
  }
  try {
    for (int i = 1; i < argc; ++i) fprm::bench_path(argv[i]);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fprm_model_path_bench: %s\n", error.what());
    return 1;
  }
  return 0;
}
