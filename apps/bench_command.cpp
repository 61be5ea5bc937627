// fprm bench: every planner on every scene with seeds 1..N, each run a separate `fprm plan`
// process, written as OMPL benchmark logs (docs/ompl.md) for ompl_benchmark_statistics and
// Planner Arena, with a summary table on stdout. Ctrl-C or SIGTERM stops the run in progress
// and ends the benchmark (docs/commands.md, "Cancellation"): each log on disk then holds every
// finished run and nothing of the interrupted one.

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <thread>

#include "apps/benchmark_log.hpp"
#include "apps/cancellation.hpp"
#include "apps/child_process.hpp"
#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/ompl_plan.hpp"
#include "apps/refused_path.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/atomic_file.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/io/scene_file.hpp"

namespace fprm::cli {

namespace {

namespace fs = std::filesystem;

/// A run is killed once it has taken kKillFactor times its budget plus kKillGrace seconds:
/// planners check the budget between local plans, and one local plan (or the validation of a
/// long path) can take seconds, but a run beyond this has hung.
constexpr double kKillFactor = 2.0;
constexpr double kKillGrace = 30.0;

struct BenchFlags {
  std::vector<std::string> scenes;
  std::string planners = "fprm,ompl:RRTConnect";
  int runs = 5;
  double max_time = 30.0;
  int threads = 1;
  std::string out = "bench.log";
};

/// A planner of --planners: its name in the log (as given) and what its runs are given.
struct NamedPlanner {
  std::string name;
  PlannerSpec spec;
};

std::vector<NamedPlanner> planner_list(const std::string& text) {
  std::vector<NamedPlanner> out;
  std::stringstream in(text);
  for (std::string name; std::getline(in, name, ',');) {
    PlannerSpec spec = parse_planner_spec(name, "--planners");
    if (std::none_of(out.begin(), out.end(), [&](const NamedPlanner& p) { return p.name == name; }))
      out.push_back({name, std::move(spec)});
  }
  if (out.empty()) throw InputError("", "--planners", text, "names no planner");
  return out;
}

/// meshes/box/scene.json is "box"; bench/scenes/box_variants/lower.json is "lower"; a scene.json
/// in the working directory is named after that directory.
std::string scene_name(const std::string& path) {
  const fs::path p = fs::absolute(path);
  const std::string stem = p.stem().string();
  return stem == "scene" ? p.parent_path().filename().string() : stem;
}

/// FILE.log for one scene; FILE-NAME.log for each of several.
std::string log_path(const std::string& out, const std::string& name, bool several) {
  if (!several) return out;
  fs::path p(out);
  const std::string extension = p.has_extension() ? p.extension().string() : ".log";
  return (p.parent_path() / (p.stem().string() + "-" + name + extension)).string();
}

std::string now_iso() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  return text;
}

std::string host_name() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? name : "UNKNOWN";
}

std::string cpu_info() {
  std::ifstream in("/proc/cpuinfo");
  std::string model;
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + "\n" + std::to_string(std::thread::hardware_concurrency()) + " hardware threads\n";
}

std::string setup_text(const Scene& scene, const PlannerSettings& settings, const BenchFlags& f) {
  std::ostringstream out;
  out << "scene " << scene.path << "\nplate " << scene.plate.length << " m x " << scene.plate.width
      << " m x " << scene.plate.thickness << " m, " << scene.plate.control_points
      << " control points\nresolution " << settings.options.resolution << " m\n"
      << f.threads << " threads per run; every planner stops at its first path; paths are not "
      << "smoothed; each run is one `fprm plan --seed S` process\n";
  return out.str();
}

std::string text(double value) {
  std::ostringstream out;
  out << std::setprecision(10) << value;
  return out.str();
}

nlohmann::json read_json(const std::string& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in, nullptr, false);  // discarded (not an object) if malformed
}

struct RunFiles {
  std::string path, out, err;
};

/// What a run tells beside its properties.
struct RunNotes {
  std::optional<RefusedPath> refusal;  ///< set if the validator refused the path
  /// An OMPL planner's parameters as it ran (`planner_settings` of its statistics).
  std::map<std::string, std::string> planner_settings;
};

/// The f-PRM settings of the scene, as OMPL logs a planner's parameters.
std::map<std::string, std::string> fprm_settings(const PlannerOptions& o) {
  return {{"strategy", std::string(to_string(o.strategy))},
          {"resolution", text(o.resolution)},
          {"grasps_per_step", std::to_string(o.grasps_per_step)},
          {"poses_per_grasp", std::to_string(o.poses_per_grasp)},
          {"neighbors", std::to_string(o.neighbors)},
          {"enhancement_nodes", std::to_string(o.enhancement_nodes)},
          {"max_walk_steps", std::to_string(o.max_walk_steps)},
          {"max_reflections", std::to_string(o.max_reflections)},
          {"slide_origins", std::to_string(o.slide_origins)},
          {"sampler", std::string(to_string(o.sampler))},
          {"tree_share", text(o.tree_share)},
          {"tree_steps", std::string(to_string(o.tree_steps))}};
}

/// One `fprm plan` run and, if it wrote a path, `fprm validate` of it, as OMPL run properties;
/// nothing once `cancel` is set. A path the validator refuses is kept in the directory
/// `refused` (keep_refused_path), and `notes` says where and why.
std::optional<BenchmarkRun> bench_run(const std::string& scene, const NamedPlanner& named, int seed,
                                      const BenchFlags& flags, const RunFiles& files,
                                      const std::string& refused, RunNotes& notes,
                                      const std::atomic<bool>& cancel) {
  const std::string exe = own_executable();
  fs::remove(files.path);
  const PlannerSpec& spec = named.spec;
  std::vector<std::string> arguments = {exe, "plan", scene, "--planner", spec.planner};
  for (const std::string& parameter : spec.parameters)
    arguments.insert(arguments.end(), {"--planner-param", parameter});
  arguments.insert(arguments.end(),
                   {"--seed", std::to_string(seed), "--max-time", text(flags.max_time), "--threads",
                    std::to_string(flags.threads), "--quiet", "--no-smooth", "--json-stats",
                    "--out", files.path});
  const ChildResult plan = run_child(arguments, files.out, files.err,
                                     kKillFactor * flags.max_time + kKillGrace, &cancel);
  if (plan.cancelled) return std::nullopt;
  BenchmarkRun run;
  run["seed INTEGER"] = std::to_string(seed);
  run["exit code INTEGER"] = std::to_string(plan.exit_code);
  const bool solved = plan.exit_code == exit_code::ok;
  run["solved BOOLEAN"] = solved ? "1" : "0";
  BenchmarkStatus status = BenchmarkStatus::crash;
  if (solved) status = BenchmarkStatus::exact_solution;
  if (plan.exit_code == exit_code::no_path) status = BenchmarkStatus::timeout;
  if (plan.killed) status = BenchmarkStatus::abort;
  run["status ENUM"] = std::to_string(static_cast<int>(status));
  run["time REAL"] = text(plan.seconds);
  run["cpu time REAL"] = text(plan.cpu_seconds);
  const nlohmann::json stats = read_json(files.out);
  if (stats.is_object()) {
    const bool fprm = spec.planner == "fprm";
    const auto count = [&](const char* key) {
      return stats.contains(key) ? std::to_string(stats[key].get<std::uint64_t>()) : "";
    };
    run["time REAL"] = text(stats.value("seconds", plan.seconds));
    run["graph states INTEGER"] = count(fprm ? "nodes" : "graph_states");
    run["graph motions INTEGER"] = count(fprm ? "edges" : "graph_motions");
    run["local plans INTEGER"] = count("local_plans");
    run["equilibria solved INTEGER"] = count("equilibria");
    run["collision checks INTEGER"] = count("collision_checks");
    // OMPL runs: why motions were refused. Words only in the name (ompl_benchmark_statistics
    // makes it an SQL column name).
    const nlohmann::json failures = stats.value("local_plan_failures", nlohmann::json::object());
    for (auto it = failures.begin(); it != failures.end(); ++it) {
      std::string name = "refused " + it.key();
      std::replace_if(
          name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, ' ');
      run[name + " INTEGER"] = std::to_string(it.value().get<std::uint64_t>());
    }
    const nlohmann::json settings = stats.value("planner_settings", nlohmann::json::object());
    for (auto it = settings.begin(); it != settings.end(); ++it)
      if (it.value().is_string()) notes.planner_settings[it.key()] = it.value().get<std::string>();
  }
  if (!solved) return run;
  const ChildResult validate =
      run_child({exe, "validate", scene, files.path, "--json"}, files.out, files.err,
                kKillFactor * flags.max_time + kKillGrace, &cancel);
  if (validate.cancelled) return std::nullopt;
  const nlohmann::json report = read_json(files.out);
  run["correct solution BOOLEAN"] = validate.exit_code == exit_code::ok ? "1" : "0";
  if (validate.exit_code != exit_code::ok)
    notes.refusal = keep_refused_path(refused, named.name, seed, files.path, files.out);
  if (report.is_object()) {
    run["solution length REAL"] = text(report.value("length", 0.0));
    run["waypoints INTEGER"] = std::to_string(report.value("waypoints", 0));
  }
  return run;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// One CSV row per scene and planner: success, validity and medians over solved runs.
void print_summary(std::ostream& out, const std::string& scene, const BenchmarkPlanner& p) {
  std::vector<double> times, cpu_times, states;
  std::size_t valid = 0;
  for (const BenchmarkRun& run : p.runs) {
    if (run.at("solved BOOLEAN") != "1") continue;
    times.push_back(std::stod(run.at("time REAL")));
    cpu_times.push_back(std::stod(run.at("cpu time REAL")));
    if (const auto it = run.find("graph states INTEGER"); it != run.end() && !it->second.empty())
      states.push_back(std::stod(it->second));
    const auto correct = run.find("correct solution BOOLEAN");
    valid += correct != run.end() && correct->second == "1";
  }
  out << scene << "," << p.name << "," << p.runs.size() << "," << times.size() << "," << valid
      << "," << (times.empty() ? "" : text(median(times))) << ","
      << (cpu_times.empty() ? "" : text(median(cpu_times))) << ","
      << (states.empty() ? "" : text(median(states))) << "\n";
}

int run_bench(const BenchFlags& flags) {
  // A signal stops the run in progress; the logs keep every finished run.
  const Cancellation cancellation(Cancellation::Mode::cooperative);
  if (flags.runs < 1) throw InputError("", "--runs", std::to_string(flags.runs), "must be >= 1");
  if (!(flags.max_time > 0.0))
    throw InputError("", "--max-time", text(flags.max_time), "must be positive");
  if (flags.threads < 1)
    throw InputError("", "--threads", std::to_string(flags.threads), "must be >= 1");
  const std::vector<NamedPlanner> planners = planner_list(flags.planners);
  // Every scene is read first: bad input fails before any run.
  std::vector<Scene> scenes;
  for (const std::string& file : flags.scenes) scenes.push_back(read_scene(file));
  const fs::path scratch = fs::temp_directory_path() / ("fprm_bench_" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const RunFiles files{(scratch / "path.json").string(), (scratch / "out.txt").string(),
                       (scratch / "err.txt").string()};
  const std::size_t total = scenes.size() * planners.size() * std::size_t(flags.runs);
  std::cerr << "fprm bench: " << scenes.size() << " scenes x " << planners.size() << " planners x "
            << flags.runs << " runs of at most " << flags.max_time << " s\n";
  std::cout << "scene,planner,runs,solved,valid,median_time_s,median_cpu_s,median_graph_states\n";
  std::size_t done = 0;
  for (const Scene& scene : scenes) {
    const PlannerSettings settings =
        parse_planner_settings(scene.planner, scene.path, scene.plate, scene.workspace);
    BenchmarkExperiment experiment;
    experiment.name = scene_name(scene.path);
    experiment.host = host_name();
    experiment.date = now_iso();
    experiment.setup = setup_text(scene, settings, flags);
    experiment.cpu_info = cpu_info();
    experiment.seed = 1;
    experiment.time_limit = flags.max_time;
    experiment.run_count = std::size_t(flags.runs);
    const std::string log = log_path(flags.out, experiment.name, scenes.size() > 1);
    const auto started = std::chrono::steady_clock::now();
    for (const NamedPlanner& named : planners) {
      const std::string& planner = named.name;
      // Its settings, as OMPL's own logs give a planner's parameters: the scene's for f-PRM, the
      // first run's report for an OMPL planner (OMPL derives its defaults from the scene).
      experiment.planners.push_back(BenchmarkPlanner{planner,
                                                     planner == "fprm"
                                                         ? fprm_settings(settings.options)
                                                         : std::map<std::string, std::string>{},
                                                     {}});
      for (int seed = 1; seed <= flags.runs; ++seed) {
        std::optional<BenchmarkRun> measured;
        RunNotes notes;
        try {
          measured = bench_run(scene.path, named, seed, flags, files, refused_directory(log), notes,
                               cancellation.flag());
        } catch (const std::exception& error) {
          // Whatever went wrong with this run (its output unreadable, say) costs only this run.
          std::cerr << "fprm bench: " << experiment.name << " " << planner << " seed " << seed
                    << ": " << error.what() << "\n";
          measured = BenchmarkRun{{"seed INTEGER", std::to_string(seed)},
                                  {"solved BOOLEAN", "0"},
                                  {"status ENUM", std::to_string(int(BenchmarkStatus::crash))},
                                  {"time REAL", text(flags.max_time)}};
        }
        if (cancellation.cancelled()) {
          fs::remove_all(scratch);
          std::cerr << "fprm bench: cancelled by a signal after " << done << " of " << total
                    << " runs; the run in progress is not recorded"
                    << (experiment.planners.front().runs.empty()
                            ? std::string(", no log written for ") + experiment.name
                            : ", " + log + " holds the finished runs")
                    << "\n";
          return cancellation.exit_code();
        }
        BenchmarkRun run = std::move(*measured);
        ++done;
        std::cerr << "fprm bench: [" << done << "/" << total << "] " << experiment.name << " "
                  << planner << " seed " << seed << ": "
                  << (run["solved BOOLEAN"] == "1" ? "solved" : "not solved") << " in "
                  << std::fixed << std::setprecision(2) << std::stod(run["time REAL"]) << " s"
                  << (run.count("correct solution BOOLEAN")
                          ? (run["correct solution BOOLEAN"] == "1" ? ", path valid"
                                                                    : ", path NOT valid")
                          : "")
                  << (notes.refusal ? " (" + notes.refusal->first_problem + "; kept as " +
                                          notes.refusal->kept + ")"
                                    : "")
                  << "\n";
        if (experiment.planners.back().common.empty())
          experiment.planners.back().common = notes.planner_settings;
        experiment.planners.back().runs.push_back(std::move(run));
        experiment.total_seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        // Rewritten after every run: an interrupted benchmark keeps what it measured.
        write_file_atomically(log,
                              [&](std::ostream& out) { write_benchmark_log(out, experiment); });
      }
      print_summary(std::cout, experiment.name, experiment.planners.back());
    }
    std::cerr << "fprm bench: wrote " << log << "\n";
  }
  fs::remove_all(scratch);
  return exit_code::ok;
}

}  // namespace

void add_bench_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<BenchFlags>();
  CLI::App* command = app.add_subcommand(
      "bench",
      "Run planners on scenes over seeds 1..N and write OMPL benchmark logs (exit 0 when every "
      "run was recorded, solved or not; 2 bad input)");
  command->add_option("scenes", flags->scenes, "Scene files (fprm-scene JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--planners", flags->planners,
                      "Comma-separated planners: fprm and ompl:NAME (default "
                      "fprm,ompl:RRTConnect; see fprm plan --planner)");
  command->add_option("--runs", flags->runs, "Runs per planner and scene, seeds 1..N (default 5)");
  command->add_option("--max-time", flags->max_time, "Wall-time budget per run, s (default 30)");
  command->add_option("--threads", flags->threads, "Threads per run (default 1)");
  command->add_option("--out", flags->out,
                      "Log file (default bench.log); with several scenes FILE-SCENE.log each");
  command->callback([flags, &action] { action = [flags] { return run_bench(*flags); }; });
}

}  // namespace fprm::cli
