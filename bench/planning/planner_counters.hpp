#pragma once
// PlannerStats as Google Benchmark counters, one set of names for every planner benchmark.

#include <benchmark/benchmark.h>

#include "fprm/planning/flexible_prm.hpp"

namespace fprm::bench {

inline void report_planner_stats(benchmark::State& state, const PlannerStats& s) {
  state.counters["nodes"] = double(s.nodes);
  state.counters["edges"] = double(s.edges);
  state.counters["local_plans"] = double(s.local_plans);
  state.counters["equilibria"] = double(s.equilibria);
  state.counters["checks"] = double(s.collision_checks);
  state.counters["plan_equilibria"] = double(s.plan_equilibria);
  state.counters["walk_equilibria"] = double(s.walk_equilibria);
  state.counters["walk_legs"] = double(s.walk_legs);
  state.counters["plans_skipped"] = double(s.local_plans_skipped);
  state.counters["walk_nodes"] = double(s.walk_nodes);
  state.counters["sampling_s"] = s.sampling_seconds;
  state.counters["connection_s"] = s.connection_seconds;
  state.counters["enhancement_s"] = s.enhancement_seconds;
  state.counters["path_s"] = s.path_seconds;
}

}  // namespace fprm::bench
