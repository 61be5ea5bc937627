#include "fprm/io/equilibrium_json.hpp"

#include <cmath>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/io/json_reader.hpp"

namespace fprm {

nlohmann::json control_points_to_json(const ControlPoints& points) {
  nlohmann::json array = nlohmann::json::array();
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    array.push_back({points(0, i), 0.0, points(1, i)});
  return array;
}

ControlPoints control_points_from_json(const nlohmann::json& value, int count,
                                       const std::string& source, const std::string& key) {
  const auto fail = [&](const std::string& reason) {
    throw InputError(source, key, json_excerpt(value), reason);
  };
  if (!value.is_array() || static_cast<int>(value.size()) != count)
    fail("must be an array of " + std::to_string(count) + " points [x1, 0, x3]");
  ControlPoints points(2, count);
  for (int i = 0; i < count; ++i) {
    const nlohmann::json& point = value[i];
    // A point's error names the point itself, so that the message shows the offending value.
    const auto fail = [&](const std::string& reason) {
      throw InputError(source, key + "[" + std::to_string(i) + "]", json_excerpt(point), reason);
    };
    if (!point.is_array() || point.size() != 3 || !point[0].is_number() || !point[1].is_number() ||
        !point[2].is_number())
      fail("must be three numbers [x1, 0, x3]");
    const double x1 = point[0].get<double>(), x2 = point[1].get<double>(),
                 x3 = point[2].get<double>();
    if (!(std::abs(x1) <= limits::kMaxCoordinate && std::abs(x3) <= limits::kMaxCoordinate))
      fail("must be finite and within +-1e6 m");
    if (x2 != 0.0) fail("must lie in the x1-x3 plane (x2 = 0)");
    points.col(i) << x1, x3;
  }
  return points;
}

nlohmann::json grasp_to_json(const Grasp& grasp) { return {grasp.x1, grasp.x3, grasp.theta}; }

nlohmann::json finite_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace fprm
