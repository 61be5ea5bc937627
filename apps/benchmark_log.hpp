#pragma once
// OMPL's benchmark log format (docs/ompl.md; OMPL's "benchmark logfile format"), which
// ompl_benchmark_statistics loads into a database and Planner Arena plots. One log holds one
// experiment: one problem, every planner's runs.

#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace fprm::cli {

/// OMPL's PlannerStatus values (ompl/base/PlannerStatus.h), in order: the log's one enum type.
enum class BenchmarkStatus {
  unknown = 0,
  invalid_start,
  invalid_goal,
  unrecognized_goal_type,
  timeout,
  approximate_solution,
  exact_solution,
  crash,
  abort
};

/// One run: property ("name TYPE", TYPE one of BOOLEAN, INTEGER, REAL, ENUM) -> value as text
/// (no "; " inside; an empty value is a missing one).
using BenchmarkRun = std::map<std::string, std::string>;

struct BenchmarkPlanner {
  std::string name;
  std::map<std::string, std::string> common;  ///< settings shared by its runs: name -> value
  std::vector<BenchmarkRun> runs;
};

struct BenchmarkExperiment {
  std::string name;             ///< one word is safest (Planner Arena's menus)
  std::string host, date;       ///< date as ISO 8601 ("2026-12-17T14:00:00")
  std::string setup, cpu_info;  ///< free text, any number of lines
  std::uint64_t seed = 0;       ///< first seed of the runs
  double time_limit = 0.0;      ///< s per run
  double memory_limit = 0.0;    ///< MB per run; 0: none
  std::size_t run_count = 0;    ///< runs per planner asked for
  double total_seconds = 0.0;   ///< spent collecting the data
  std::vector<BenchmarkPlanner> planners;
};

/// Writes `experiment` as OMPL's Benchmark::saveResultsToStream does: each planner's properties
/// are the union of its runs', sorted, and a run lacking one leaves it empty.
void write_benchmark_log(std::ostream& out, const BenchmarkExperiment& experiment);

}  // namespace fprm::cli
