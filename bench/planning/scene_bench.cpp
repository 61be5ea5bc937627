// f-PRM on the bundled scenes (meshes/<scene>/scene.json) with the real mechanics and collision
// backends: one run per (scene, seed, mode), flexible and the rigid baseline side by side. Each
// run is one Google Benchmark row with counters (machine-readable with --benchmark_format=csv);
// after the rows, a summary table per scene and mode on stdout: success rate, median and max
// wall time, medians of nodes, edges, equilibria and collision checks, and the time by phase.
// Usage: fprm_planning_scene_bench [--benchmark_filter=slot] (each run is capped by the scene's
// planner.max_time, 60 s for the bundled ones).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "bench/planning/planner_counters.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/collision_validator.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"
#include "fprm/planning/flexible_prm.hpp"

namespace fprm {
namespace {

struct Run {
  bool solved = false;
  double seconds = 0.0;
  PlannerStats stats;
};

std::map<std::string, std::vector<Run>>& runs() {
  static std::map<std::string, std::vector<Run>> all;
  return all;
}

Configuration configuration(const ConfigurationSpec& spec) {
  Configuration c;
  c.grasp = spec.grasp;
  c.pose = spec.pose;
  if (spec.control_points) c.shape = *spec.control_points;
  return c;
}

void BM_Scene(benchmark::State& state, const std::string& name) {
  const Scene scene = read_scene(std::string(FPRM_MESHES_DIR) + "/" + name + "/scene.json");
  const EquilibriumShapeSolver solver(scene.plate);
  const ObstacleAssembly assembly = ObstacleAssembly::load(scene.obstacles);
  const CollisionWorld world(assembly);
  ValidityRules rules;
  rules.workspace = scene.workspace;
  rules.clearance = scene.clearance;
  const CollisionValidator validator(scene.plate, world, rules);
  PlannerOptions options;
  options.seed = static_cast<std::uint64_t>(state.range(0));
  options.rigid = state.range(1) != 0;
  options.workspace = scene.workspace;
  options.resolution = scene.planner.value("resolution", 0.0);
  const double max_time = scene.planner.value("max_time", 60.0);
  Run run;
  for (auto _ : state) {
    FlexiblePrm planner(scene.plate, solver, validator, options);
    const auto begin = std::chrono::steady_clock::now();
    planner.set_query(configuration(scene.start), configuration(scene.goal));
    run.solved =
        planner.solve(TerminationCondition::after_seconds(max_time)) == PlannerStatus::solved;
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    run.stats = planner.stats();
  }
  const PlannerStats& s = run.stats;
  state.counters["solved"] = run.solved;
  state.counters["seconds"] = run.seconds;
  bench::report_planner_stats(state, s);
  runs()[name + (options.rigid ? " rigid" : " flexible")].push_back(run);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty()      ? 0.0
         : v.size() % 2 ? v[v.size() / 2]
                        : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

void print_summary() {
  std::printf(
      "\nscene,mode,runs,success_rate,median_s,max_s,median_nodes,median_edges,"
      "median_equilibria,median_checks,sampling_s,connection_s,enhancement_s,path_s\n");
  for (const auto& [key, list] : runs()) {
    std::vector<double> t, nodes, edges, eq, checks, samp, conn, enh, path;
    int solved = 0;
    for (const Run& r : list) {
      solved += r.solved;
      t.push_back(r.seconds);
      nodes.push_back(double(r.stats.nodes));
      edges.push_back(double(r.stats.edges));
      eq.push_back(double(r.stats.equilibria));
      checks.push_back(double(r.stats.collision_checks));
      samp.push_back(r.stats.sampling_seconds);
      conn.push_back(r.stats.connection_seconds);
      enh.push_back(r.stats.enhancement_seconds);
      path.push_back(r.stats.path_seconds);
    }
    const std::string scene = key.substr(0, key.find(' ')), mode = key.substr(key.find(' ') + 1);
    std::printf("%s,%s,%zu,%.2f,%.2f,%.2f,%.0f,%.0f,%.0f,%.0f,%.2f,%.2f,%.2f,%.2f\n", scene.c_str(),
                mode.c_str(), list.size(), double(solved) / double(list.size()), median(t),
                *std::max_element(t.begin(), t.end()), median(nodes), median(edges), median(eq),
                median(checks), median(samp), median(conn), median(enh), median(path));
  }
}

}  // namespace
}  // namespace fprm

int main(int argc, char** argv) {
  for (const char* scene : {"slot", "pipes", "box"})
    benchmark::RegisterBenchmark((std::string("scene/") + scene).c_str(), fprm::BM_Scene,
                                 std::string(scene))
        ->ArgsProduct({benchmark::CreateDenseRange(1, 10, 1), {0, 1}})
        ->ArgNames({"seed", "rigid"})
        ->Unit(benchmark::kSecond)
        ->Iterations(1);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  fprm::print_summary();
}
