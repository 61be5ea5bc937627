#include "conversions.hpp"

#include <cmath>

#include "fprm/api/value_checks.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/json_reader.hpp"

namespace fprm::python {

ControlPoints control_points(const std::string& name, const PointRows& rows) {
  if (rows.rows() < 5)
    throw InputError("", name, std::to_string(rows.rows()) + " rows",
                     "needs at least 5 control points (rows of x1, x3)");
  if (!rows.allFinite()) throw InputError("", name, "", "must be finite numbers");
  return rows.transpose();
}

Grasp grasp_value(const std::string& name, const std::vector<double>& values) {
  return checked_grasp(name, values);
}

py::tuple grasp_tuple(const Grasp& grasp) {
  return py::make_tuple(grasp.x1, grasp.x3, grasp.theta);
}

py::object to_python(const nlohmann::json& value) {
  return py::module_::import("json").attr("loads")(value.dump());
}

nlohmann::json to_json(const std::string& name, const py::handle& value) {
  std::string text;
  try {
    text = py::module_::import("json")
               .attr("dumps")(value, py::arg("allow_nan") = false)
               .cast<std::string>();
  } catch (const py::error_already_set& error) {
    throw InputError("", name, "", std::string("is not JSON: ") + error.what());
  }
  return parse_json_text(text, name);
}

}  // namespace fprm::python
