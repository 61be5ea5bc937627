#pragma once
// Values between fprm and Python: control points as (n+1, 2) arrays (row i = x1, x3 of P_i, m),
// grasps as (x1, x3, theta) tuples, JSON as Python objects, and errors that never crash Python.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/grasp.hpp"

namespace fprm::python {

namespace py = pybind11;

/// Control points as Python sees them: one row per point.
using PointRows = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;

inline PointRows point_rows(const ControlPoints& points) { return points.transpose(); }
/// Throws InputError naming `name` unless `rows` has at least 5 finite rows.
ControlPoints control_points(const std::string& name, const PointRows& rows);

/// A sequence of three numbers (x1, x3, theta) as a grasp, range-checked (api/value_checks.hpp).
Grasp grasp_value(const std::string& name, const std::vector<double>& values);
py::tuple grasp_tuple(const Grasp& grasp);

py::object to_python(const nlohmann::json& value);
/// A JSON-serialisable Python object (dict, list, numbers, strings) as JSON; throws InputError
/// naming `name` for anything else.
nlohmann::json to_json(const std::string& name, const py::handle& value);

void bind_mechanics(py::module_& m);
void bind_scene(py::module_& m);
void bind_paths(py::module_& m);
void bind_outputs(py::module_& m);

}  // namespace fprm::python
