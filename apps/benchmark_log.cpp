#include "apps/benchmark_log.hpp"

#include <set>

namespace fprm::cli {

namespace {

// OMPL's PlannerStatus::asString() of each BenchmarkStatus, in order.
constexpr const char* kStatusNames[] = {
    "Unknown status",         "Invalid start", "Invalid goal",
    "Unrecognized goal type", "Timeout",       "Approximate solution",
    "Exact solution",         "Crash",         "Abort"};

void write_multiline(std::ostream& out, const std::string& text) {
  out << "<<<|\n" << text;
  if (!text.empty() && text.back() != '\n') out << "\n";
  out << "|>>>\n";
}

}  // namespace

void write_benchmark_log(std::ostream& out, const BenchmarkExperiment& e) {
  out << "fprm version " << FPRM_VERSION << "\n";
  out << "Experiment " << (e.name.empty() ? "NO_NAME" : e.name) << "\n";
  out << "0 experiment properties\n";
  out << "Running on " << (e.host.empty() ? "UNKNOWN" : e.host) << "\n";
  out << "Starting at " << e.date << "\n";
  write_multiline(out, e.setup);
  write_multiline(out, e.cpu_info);
  out << e.seed << " is the random seed\n";
  out << e.time_limit << " seconds per run\n";
  out << e.memory_limit << " MB per run\n";
  out << e.run_count << " runs per planner\n";
  out << e.total_seconds << " seconds spent to collect the data\n";
  out << "1 enum type\nstatus";
  for (const char* name : kStatusNames) out << "|" << name;
  out << "\n" << e.planners.size() << " planners\n";
  for (const BenchmarkPlanner& planner : e.planners) {
    out << planner.name << "\n" << planner.common.size() << " common properties\n";
    for (const auto& [name, value] : planner.common) out << name << " = " << value << "\n";
    std::set<std::string> properties;
    for (const BenchmarkRun& run : planner.runs)
      for (const auto& [name, value] : run) properties.insert(name);
    out << properties.size() << " properties for each run\n";
    for (const std::string& name : properties) out << name << "\n";
    out << planner.runs.size() << " runs\n";
    for (const BenchmarkRun& run : planner.runs) {
      for (const std::string& name : properties) {
        const auto it = run.find(name);
        if (it != run.end()) out << it->second;
        out << "; ";
      }
      out << "\n";
    }
    out << ".\n";
  }
}

}  // namespace fprm::cli
