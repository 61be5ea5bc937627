// Plates, materials, equilibria and plate meshes.

#include <pybind11/stl.h>

#include "conversions.hpp"
#include "fprm/api/solve_plate.hpp"
#include "fprm/api/value_checks.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/plate_surface.hpp"
#include "fprm/io/plate_file.hpp"
#include "fprm/mechanics/elastic_energy.hpp"
#include "fprm/mechanics/elastic_limits.hpp"

namespace fprm::python {

namespace {

/// A million midline points is far finer than any plot needs (fprm solve --samples' bound).
constexpr int kMaxSamples = 1'000'000;

Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> midline(const ControlPoints& points,
                                                                  int samples) {
  require_count("samples", samples, 2, kMaxSamples);
  const BezierCurve curve(points);
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> xyz(samples, 3);
  for (int j = 0; j < samples; ++j) {
    const Eigen::Vector2d point = curve.evaluate(static_cast<double>(j) / (samples - 1));
    xyz.row(j) << point.x(), 0.0, point.y();
  }
  return xyz;
}

}  // namespace

void bind_mechanics(py::module_& m) {
  py::class_<Material>(m, "Material", "A linear elastic material (SI units).")
      .def_readonly("youngs_modulus", &Material::youngs_modulus, "E, Pa")
      .def_readonly("poisson_ratio", &Material::poisson_ratio, "nu")
      .def_readonly("yield_strain", &Material::yield_strain, "epsilon_max, the elastic limit")
      .def_readonly("name", &Material::name, "preset name, or '' for given values")
      .def("__repr__", [](const Material& material) {
        return "fprm.Material(" +
               (material.name.empty() ? std::string("E=") + std::to_string(material.youngs_modulus)
                                      : material.name) +
               ")";
      });

  py::class_<PlateSpec>(m, "Plate",
                        "A plate L x W x h whose midline is a Bezier curve (docs/plate-format.md). "
                        "Made by read_plate or make_plate; read-only.")
      .def_property_readonly(
          "length", [](const PlateSpec& p) { return p.plate.length; }, "L, m")
      .def_property_readonly(
          "width", [](const PlateSpec& p) { return p.plate.width; }, "W, m")
      .def_property_readonly(
          "thickness", [](const PlateSpec& p) { return p.plate.thickness; }, "h, m")
      .def_property_readonly("material", [](const PlateSpec& p) { return p.plate.material; })
      .def_property_readonly(
          "control_points", [](const PlateSpec& p) { return p.plate.control_points; },
          "n+1, the Bezier model's control points")
      .def_readonly("control_points_given", &PlateSpec::control_points_given,
                    "False when fprm chose the count")
      .def_property_readonly(
          "bending_stiffness", [](const PlateSpec& p) { return p.plate.bending_stiffness(); },
          "B = E h^3 W / (12 (1 - nu^2)), N m^2")
      .def_property_readonly(
          "curvature_limit", [](const PlateSpec& p) { return p.plate.curvature_limit(); },
          "2 epsilon_max / h, 1/m")
      .def(
          "to_dict", [](const PlateSpec& p) { return to_python(plate_to_json(p.plate)); },
          "The plate object as path files write it (material as its three numbers).")
      .def("__repr__", [](const PlateSpec& p) {
        return "fprm.Plate(length=" + std::to_string(p.plate.length) +
               ", thickness=" + std::to_string(p.plate.thickness) + ")";
      });

  m.def("read_plate", &read_plate_file, py::arg("file"),
        "Reads a plate file (or a scene file's plate). ValueError naming the file and key for "
        "bad input.");
  m.def(
      "make_plate",
      [](const py::dict& plate) { return parse_plate(to_json("plate", plate), "plate", ""); },
      py::arg("plate"),
      "A plate from a dict in the plate format, e.g. {'length': 0.6, 'width': 0.08, "
      "'thickness': 3e-4, 'material': 'aluminum'}; checked like a file.");

  py::class_<PlateSolution>(m, "Solution", "One equilibrium of a plate under a grasp.")
      .def_property_readonly(
          "grasp", [](const PlateSolution& s) { return grasp_tuple(s.equilibrium.grasp); })
      .def_property_readonly(
          "control_points",
          [](const PlateSolution& s) { return point_rows(s.equilibrium.control_points); },
          "(n+1, 2) array: row i = (x1, x3) of control point P_i, m")
      .def(
          "curve",
          [](const PlateSolution& s, int samples) {
            return midline(s.equilibrium.control_points, samples);
          },
          py::arg("samples") = 101, "(samples, 3) array of midline points (x1, 0, x3), m")
      .def_property_readonly(
          "energy", [](const PlateSolution& s) { return s.equilibrium.energy.total(); }, "J")
      .def_property_readonly("bending_energy",
                             [](const PlateSolution& s) { return s.equilibrium.energy.bending; })
      .def_property_readonly("stretching_energy",
                             [](const PlateSolution& s) { return s.equilibrium.energy.stretching; })
      .def_property_readonly(
          "stretching_share",
          [](const PlateSolution& s) { return stretching_share(s.equilibrium.energy); })
      .def_property_readonly("max_strain",
                             [](const PlateSolution& s) { return s.check.max_strain; })
      .def_property_readonly("strain_limit",
                             [](const PlateSolution& s) { return s.check.strain_limit; })
      .def_property_readonly(
          "max_curvature", [](const PlateSolution& s) { return s.check.max_curvature; }, "1/m")
      .def_property_readonly("curvature_limit",
                             [](const PlateSolution& s) { return s.check.curvature_limit; })
      .def_property_readonly("reachable", [](const PlateSolution& s) { return s.check.reachable; })
      .def_property_readonly(
          "admissible", [](const PlateSolution& s) { return s.check.admissible; },
          "converged, stable and within the elastic limits")
      .def_property_readonly(
          "reason", [](const PlateSolution& s) { return s.check.reason; },
          "why not admissible ('' when admissible)")
      .def_property_readonly("stable", [](const PlateSolution& s) { return s.equilibrium.stable; })
      .def_property_readonly(
          "min_hessian_eigenvalue",
          [](const PlateSolution& s) { return s.equilibrium.min_hessian_eigenvalue; })
      .def_property_readonly("converged",
                             [](const PlateSolution& s) { return s.equilibrium.converged; })
      .def_property_readonly("iterations",
                             [](const PlateSolution& s) { return s.equilibrium.iterations; })
      .def_property_readonly("gradient_norm",
                             [](const PlateSolution& s) { return s.equilibrium.gradient_norm; })
      .def_readonly("warning", &PlateSolution::warning,
                    "non-empty when the model is too coarse for the plate (membrane locking)")
      .def_readonly("quadrature", &PlateSolution::quadrature);

  m.def(
      "solve",
      [](const PlateSpec& plate, const std::vector<double>& grasp, const std::string& method,
         const std::string& quadrature, int max_iterations) {
        const Grasp g = grasp_value("grasp", grasp);
        if (method != "newton" && method != "cg")
          throw InputError("", "method", method, "must be 'newton' or 'cg'");
        if (quadrature != "gauss" && quadrature != "simpson")
          throw InputError("", "quadrature", quadrature, "must be 'gauss' or 'simpson'");
        require_count("max_iterations", max_iterations, 0, 100'000'000);
        SolveOptions options;
        options.method = method == "cg" ? Minimizer::conjugate_gradient : Minimizer::newton;
        options.quadrature =
            quadrature == "simpson" ? Quadrature::simpson : Quadrature::gauss_legendre;
        options.max_iterations = max_iterations;
        py::gil_scoped_release release;
        return solve_plate(plate, g, options);
      },
      py::arg("plate"), py::arg("grasp"), py::kw_only(), py::arg("method") = "newton",
      py::arg("quadrature") = "gauss", py::arg("max_iterations") = 0,
      "The equilibrium of `plate` under grasp (x1, x3, theta) (m, m, rad), as fprm solve: "
      "energies, elastic limits, stability. Releases the GIL.");

  m.def(
      "bezier_curve",
      [](const PointRows& points, int samples) {
        return midline(control_points("control_points", points), samples);
      },
      py::arg("control_points"), py::arg("samples") = 101,
      "(samples, 3) midline points (x1, 0, x3) of control points given as an (n+1, 2) array.");

  m.def(
      "plate_mesh",
      [](const PlateSpec& plate, const PointRows& points, const std::vector<double>& translation,
         const std::vector<double>& rotation, bool solid, double chordal_tolerance) {
        const Pose pose = checked_pose("translation", translation, "rotation", rotation);
        PlateMeshOptions options;
        options.solid = solid;
        options.thickness = plate.plate.thickness;
        options.chordal_tolerance = chordal_tolerance;
        const TriangleMesh mesh =
            transformed(triangulate_plate(BezierCurve(control_points("control_points", points)),
                                          plate.plate.width, options),
                        pose);
        return py::make_tuple(mesh.vertices, mesh.faces);
      },
      py::arg("plate"), py::arg("control_points"), py::kw_only(),
      py::arg("translation") = std::vector<double>{0, 0, 0},
      py::arg("rotation") = std::vector<double>{0, 0, 0}, py::arg("solid") = false,
      py::arg("chordal_tolerance") = PlateMeshOptions{}.chordal_tolerance,
      "The plate's midsurface (or solid) mesh at a shape and pose as (V, F): V (n, 3) float m, "
      "F (m, 3) int.");
}

}  // namespace fprm::python
