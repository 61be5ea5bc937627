#pragma once
/// JSON helpers shared by the generators: scene files written the way docs/scene-format.md shows
/// them.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/grasp.hpp"

namespace fprm::meshgen {

/// Writes `value` indented by two spaces per level, with every array of numbers on one line.
void write_json(std::ostream& out, const nlohmann::ordered_json& value, int indent = 0);

/// [x, y, z].
nlohmann::ordered_json array3(const Eigen::Vector3d& v);

/// A scene configuration object: grasp, translation, rotation and, if given, control points
/// [[x1, 0, x3], ...].
nlohmann::ordered_json configuration_json(
    const Grasp& grasp, const Eigen::Vector3d& translation, const Eigen::Vector3d& rotation,
    const std::optional<ControlPoints>& control_points = std::nullopt);

}  // namespace fprm::meshgen
