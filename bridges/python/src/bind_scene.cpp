// Scenes (from a file or a dict), configurations, and the check of one configuration.

#include <pybind11/stl.h>

#include "conversions.hpp"
#include "fprm/api/check_configuration.hpp"
#include "fprm/api/value_checks.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/obstacle_assembly.hpp"
#include "fprm/io/json_reader.hpp"
#include "fprm/io/plate_file.hpp"
#include "fprm/io/scene_file.hpp"
#include "fprm/planning/configuration.hpp"

namespace fprm::python {

namespace {

Configuration configuration_value(const py::handle& value) {
  if (py::isinstance<Configuration>(value)) return value.cast<Configuration>();
  const auto parts = value.cast<std::vector<std::vector<double>>>();
  if (parts.size() != 3)
    throw InputError("", "configuration", "",
                     "must be a Configuration or (grasp, translation, rotation)");
  return Configuration{grasp_value("grasp", parts[0]),
                       checked_pose("translation", parts[1], "rotation", parts[2]),
                       ControlPoints()};
}

py::dict spec_dict(const ConfigurationSpec& spec) {
  py::dict d;
  d["grasp"] = grasp_tuple(spec.grasp);
  d["translation"] = Eigen::Vector3d(spec.pose.translation);
  d["rotation"] = Eigen::Vector3d(spec.pose.rotation);
  d["control_points"] =
      spec.control_points ? py::cast(point_rows(*spec.control_points)) : py::object(py::none());
  return d;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<Configuration>(m, "Configuration",
                            "A plate configuration: grasp (x1, x3, theta), pose (translation m, "
                            "rotation vector rad) and shape (control points, (n+1, 2) array).")
      .def(py::init([](const std::vector<double>& grasp, const std::vector<double>& translation,
                       const std::vector<double>& rotation, std::optional<PointRows> points) {
             return Configuration{
                 grasp_value("grasp", grasp),
                 checked_pose("translation", translation, "rotation", rotation),
                 points ? control_points("control_points", *points) : ControlPoints()};
           }),
           py::arg("grasp"), py::arg("translation") = std::vector<double>{0, 0, 0},
           py::arg("rotation") = std::vector<double>{0, 0, 0},
           py::arg("control_points") = py::none())
      .def_property_readonly("grasp", [](const Configuration& c) { return grasp_tuple(c.grasp); })
      .def_property_readonly(
          "translation", [](const Configuration& c) { return Eigen::Vector3d(c.pose.translation); })
      .def_property_readonly(
          "rotation", [](const Configuration& c) { return Eigen::Vector3d(c.pose.rotation); })
      .def_property_readonly("control_points",
                             [](const Configuration& c) { return point_rows(c.shape); })
      .def("__repr__", [](const Configuration& c) {
        return "fprm.Configuration(grasp=(" + std::to_string(c.grasp.x1) + ", " +
               std::to_string(c.grasp.x3) + ", " + std::to_string(c.grasp.theta) + "))";
      });

  py::class_<Scene>(m, "Scene",
                    "A scene (docs/scene-format.md): plate, obstacles, workspace, clearance, "
                    "start, goal and planner options. Made by read_scene or make_scene.")
      .def_readonly("path", &Scene::path, "the file (or name) it was read from")
      .def_property_readonly("plate",
                             [](const Scene& s) {
                               return PlateSpec{s.plate, s.control_points_given};
                             })
      .def_readonly("clearance", &Scene::clearance, "m")
      .def_property_readonly(
          "workspace",
          [](const Scene& s) {
            return py::make_tuple(Eigen::Vector3d(s.workspace.min()),
                                  Eigen::Vector3d(s.workspace.max()));
          },
          "(min, max) corners of the translation's box, m")
      .def_property_readonly("start", [](const Scene& s) { return spec_dict(s.start); })
      .def_property_readonly("goal", [](const Scene& s) { return spec_dict(s.goal); })
      .def_property_readonly(
          "obstacles",
          [](const Scene& s) {
            std::vector<std::string> files;
            for (const ObstaclePart& part : s.obstacles) files.push_back(part.path);
            return files;
          },
          "the obstacle mesh files, resolved")
      .def_property_readonly(
          "planner", [](const Scene& s) { return to_python(s.planner); },
          "the planner object as written")
      .def(
          "obstacle_mesh",
          [](const Scene& s) {
            const TriangleMesh mesh = ObstacleAssembly::load(s.obstacles).mesh();
            return py::make_tuple(mesh.vertices, mesh.faces);
          },
          "Every obstacle in the world frame as (V, F).")
      .def("__repr__", [](const Scene& s) { return "fprm.Scene('" + s.path + "')"; });

  m.def("read_scene", &read_scene, py::arg("file"),
        "Reads and checks a scene file. ValueError naming the file, key and value for bad "
        "input.");
  m.def(
      "make_scene",
      [](const py::dict& scene, const std::string& path) {
        return parse_scene(to_json(path, scene), path);
      },
      py::arg("scene"), py::arg("path") = "scene.json",
      "A scene from a dict in the scene format, checked exactly like a file; `path` names it in "
      "messages and relative mesh paths are resolved against its directory.");

  py::class_<ConfigurationCheck>(m, "CheckReport",
                                 "The verdict on one configuration; true when valid.")
      .def_readonly("valid", &ConfigurationCheck::valid)
      .def("__bool__", [](const ConfigurationCheck& c) { return c.valid; })
      .def_property_readonly("grasp",
                             [](const ConfigurationCheck& c) { return grasp_tuple(c.grasp); })
      .def_property_readonly(
          "control_points",
          [](const ConfigurationCheck& c) { return point_rows(c.shape.control_points); })
      .def_property_readonly("admissible",
                             [](const ConfigurationCheck& c) { return c.elastic.admissible; })
      .def_property_readonly("admissibility_reason",
                             [](const ConfigurationCheck& c) { return c.elastic.reason; })
      .def_property_readonly("stable", [](const ConfigurationCheck& c) { return c.shape.stable; })
      .def_readonly("in_workspace", &ConfigurationCheck::in_workspace)
      .def_readonly("in_collision", &ConfigurationCheck::in_collision)
      .def_readonly("clearance", &ConfigurationCheck::clearance,
                    "m between the plate's solid and the obstacles")
      .def_readonly("midsurface_clearance", &ConfigurationCheck::midsurface_clearance)
      .def_readonly("ray_clearance_upper_bound", &ConfigurationCheck::ray_clearance_upper_bound)
      .def_readonly("required_clearance", &ConfigurationCheck::required_clearance)
      .def("__repr__", [](const ConfigurationCheck& c) {
        return std::string("fprm.CheckReport(valid=") + (c.valid ? "True" : "False") + ")";
      });

  m.def(
      "check",
      [](const Scene& scene, const py::object& configuration, std::optional<std::string> warm) {
        const Configuration c = configuration_value(configuration);
        WarmStart warm_start = WarmStart::none;
        if (warm) {
          if (*warm == "start")
            warm_start = WarmStart::start;
          else if (*warm == "goal")
            warm_start = WarmStart::goal;
          else
            throw InputError("", "warm_start", *warm, "must be None, 'start' or 'goal'");
        }
        py::gil_scoped_release release;
        return check_configuration(scene, c.grasp, c.pose, warm_start);
      },
      py::arg("scene"), py::arg("configuration"), py::kw_only(), py::arg("warm_start") = py::none(),
      "Checks one configuration — a Configuration or (grasp, translation, rotation) — as fprm "
      "check: its equilibrium's elastic limits, workspace, collision and clearance. The report is "
      "true when valid. Releases the GIL.");
}

}  // namespace fprm::python
