// Paths: planning (GIL released, progress callback, Ctrl-C), path files, validation.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <exception>
#include <future>

#include "conversions.hpp"
#include "fprm/api/plan_scene.hpp"
#include "fprm/api/validate_scene_path.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/io/plate_file.hpp"

namespace fprm::python {

namespace {

/// How often (s) the waiting Python thread looks for Ctrl-C while the planner runs: quick
/// enough to feel immediate, rare enough to cost nothing.
constexpr double kSignalPollSeconds = 0.05;

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> rows_of(
    const PathFile& path, Eigen::Vector3d (*value)(const Configuration&)) {
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> rows(path.waypoints.size(), 3);
  for (std::size_t i = 0; i < path.waypoints.size(); ++i)
    rows.row(static_cast<Eigen::Index>(i)) = value(path.waypoints[i]).transpose();
  return rows;
}

py::dict progress_dict(const PlannerStats& stats) {
  py::dict d;
  d["nodes"] = stats.nodes;
  d["edges"] = stats.edges;
  d["components"] = stats.components;
  d["basic_steps"] = stats.basic_steps;
  d["equilibria"] = stats.equilibria;
  d["collision_checks"] = stats.collision_checks;
  return d;
}

/// plan_scene on a worker thread while the calling thread, GIL released, waits and polls for
/// Ctrl-C; a KeyboardInterrupt or an exception from `progress` cancels the planner at its next
/// budget check and is raised once it has stopped.
PathFile plan(const Scene& scene, std::optional<double> max_time, std::optional<std::uint64_t> seed,
              bool rigid, bool smooth, int threads, const std::string& roadmap,
              const py::object& progress) {
  PlanRequest request;
  request.max_time = max_time;
  request.seed = seed;
  request.rigid = rigid;
  request.smooth = smooth;
  request.threads = threads;
  request.roadmap = roadmap;
  std::atomic<bool> cancel{false};
  request.cancel = &cancel;
  std::exception_ptr raised;  // from Python: the callback's exception or KeyboardInterrupt
  if (!progress.is_none())
    request.progress = [&](const PlannerStats& stats) {
      py::gil_scoped_acquire gil;
      if (raised) return;
      try {
        progress(progress_dict(stats));
      } catch (...) {
        raised = std::current_exception();
        cancel = true;
      }
    };
  PlanResult result;
  {
    py::gil_scoped_release release;
    std::future<PlanResult> planned =
        std::async(std::launch::async, [&] { return plan_scene(scene, request); });
    const auto poll = std::chrono::duration<double>(kSignalPollSeconds);
    while (planned.wait_for(poll) != std::future_status::ready) {
      py::gil_scoped_acquire gil;
      if (!raised && PyErr_CheckSignals() != 0) {
        try {
          throw py::error_already_set();
        } catch (...) {
          raised = std::current_exception();
        }
        cancel = true;
      }
    }
    result = planned.get();
  }
  if (raised) std::rethrow_exception(raised);
  if (result.solved()) return result.path_file();
  return PathFile{scene.plate, {}, result.stats, {}};
}

}  // namespace

void bind_paths(py::module_& m) {
  py::class_<PathFile>(m, "Path",
                       "A path (docs/path-format.md): the plate, waypoints from start to goal, "
                       "and the planner's statistics. Empty (false) when planning found none.")
      .def_property_readonly("plate",
                             [](const PathFile& p) {
                               return PlateSpec{p.plate, true};
                             })
      .def_readonly("waypoints", &PathFile::waypoints, "list of Configuration")
      .def_property_readonly(
          "stats", [](const PathFile& p) { return to_python(p.stats); },
          "dict: status, seed, seconds, nodes, equilibria, certified_clearance ...")
      .def_property_readonly("solved", [](const PathFile& p) { return !p.waypoints.empty(); })
      .def_property_readonly("status",
                             [](const PathFile& p) {
                               return p.stats.contains("status") && p.stats["status"].is_string()
                                          ? p.stats["status"].get<std::string>()
                                          : std::string(p.waypoints.empty() ? "" : "solved");
                             })
      .def("__len__", [](const PathFile& p) { return p.waypoints.size(); })
      .def_property_readonly(
          "grasps",
          [](const PathFile& p) {
            return rows_of(p, [](const Configuration& c) {
              return Eigen::Vector3d(c.grasp.x1, c.grasp.x3, c.grasp.theta);
            });
          },
          "(N, 3) array of (x1, x3, theta)")
      .def_property_readonly(
          "translations",
          [](const PathFile& p) {
            return rows_of(
                p, [](const Configuration& c) { return Eigen::Vector3d(c.pose.translation); });
          },
          "(N, 3) array, m")
      .def_property_readonly(
          "rotations",
          [](const PathFile& p) {
            return rows_of(p,
                           [](const Configuration& c) { return Eigen::Vector3d(c.pose.rotation); });
          },
          "(N, 3) array of rotation vectors, rad")
      .def("__repr__", [](const PathFile& p) {
        return "fprm.Path(" + std::to_string(p.waypoints.size()) + " waypoints)";
      });

  m.def("read_path", &read_path_file, py::arg("file"),
        "Reads and checks a path file. ValueError naming the file and key for bad input.");
  m.def(
      "write_path",
      [](const PathFile& path, const std::string& file) { write_path_file(file, path); },
      py::arg("path"), py::arg("file"), "Writes a path file atomically (full double precision).");

  m.def("plan", &plan, py::arg("scene"), py::kw_only(), py::arg("max_time") = py::none(),
        py::arg("seed") = py::none(), py::arg("rigid") = false, py::arg("smooth") = true,
        py::arg("threads") = 0, py::arg("roadmap") = "", py::arg("progress") = py::none(),
        "Plans the scene as fprm plan does and returns the Path (empty, with the statistics, if "
        "none was found within the budget). max_time (s) and seed default to the scene's "
        "planner object; threads 0 uses all cores; roadmap names a roadmap file planned on and "
        "saved grown. progress(stats: dict) is called after every basic step. Releases the GIL; "
        "Ctrl-C stops the planner at its next budget check and raises KeyboardInterrupt.");

  py::class_<PathProblem>(m, "PathProblem")
      .def_readonly("waypoint", &PathProblem::waypoint)
      .def_readonly("what", &PathProblem::what)
      .def("__repr__", [](const PathProblem& p) {
        return "waypoint " + std::to_string(p.waypoint) + ": " + p.what;
      });
  py::class_<PathValidation>(m, "ValidationReport", "fprm validate's verdict; true when valid.")
      .def_property_readonly("valid", &PathValidation::valid)
      .def("__bool__", &PathValidation::valid)
      .def_property_readonly("problems", [](const PathValidation& v) { return v.report.problems; })
      .def_property_readonly("waypoints",
                             [](const PathValidation& v) { return v.report.waypoints; })
      .def_property_readonly("largest_step",
                             [](const PathValidation& v) { return v.report.largest_step; })
      .def_property_readonly("resolution",
                             [](const PathValidation& v) { return v.rules.resolution; })
      .def_property_readonly(
          "largest_equilibrium_drift",
          [](const PathValidation& v) { return v.report.largest_equilibrium_drift; })
      .def_property_readonly("largest_energy",
                             [](const PathValidation& v) { return v.report.largest_energy; })
      .def_property_readonly("length", [](const PathValidation& v) { return v.report.length; })
      .def_property_readonly(
          "certified_clearance",
          [](const PathValidation& v) { return v.report.certified_clearance; },
          "m over the whole motion (meaningful when valid)")
      .def_property_readonly("least_self_distance",
                             [](const PathValidation& v) { return v.report.least_self_distance; })
      .def("__repr__", [](const PathValidation& v) {
        return std::string("fprm.ValidationReport(valid=") + (v.valid() ? "True" : "False") +
               ", problems=" + std::to_string(v.report.problems.size()) + ")";
      });
  m.def(
      "validate",
      [](const Scene& scene, const PathFile& path, int threads) {
        py::gil_scoped_release release;
        return validate_scene_path(scene, path, "path", threads);
      },
      py::arg("scene"), py::arg("path"), py::kw_only(), py::arg("threads") = 0,
      "Re-checks a path against its scene as fprm validate does; the report is true when valid. "
      "threads 0 uses all cores; the report does not depend on it. Releases the GIL.");
}

}  // namespace fprm::python
