#pragma once
/// JSON forms of shapes and equilibria shared by `fprm solve --json`, path files and scenes.

#include <nlohmann/json.hpp>
#include <string>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/grasp.hpp"

namespace fprm {

/// Control points as docs/path-format.md writes them: [[x1, 0, x3], ...] in the plate frame,
/// metres.
nlohmann::json control_points_to_json(const ControlPoints& points);

/// Inverse of control_points_to_json. Requires `count` points, each three finite numbers with
/// x2 == 0; throws InputError naming `source` and `key`.
ControlPoints control_points_from_json(const nlohmann::json& value, int count,
                                       const std::string& source, const std::string& key);

nlohmann::json grasp_to_json(const Grasp& grasp);

/// `value`, or null where it is not finite (JSON has no infinity: an unbounded clearance).
nlohmann::json finite_or_null(double value);

}  // namespace fprm
