#pragma once
/// The plate JSON object of docs/plate-format.md: `length`, `width`, `thickness`, optional
/// `control_points` and `model`, and either `material` (a preset name) or `youngs_modulus`,
/// `poisson_ratio`, `yield_strain`. SI units.

#include <nlohmann/json.hpp>
#include <string>

#include "fprm/mechanics/plate.hpp"
#include "fprm/mechanics/quadrature.hpp"

namespace fprm {

/// Most control points a plate may have: fprm validate re-minimizes every waypoint with a
/// Gauss rule of 6(n+1) points (validation_solve_options), and the largest rule fprm builds has
/// kMaxGaussPoints.
inline constexpr int kMaxControlPoints = kMaxGaussPoints / 6;

struct PlateSpec {
  Plate plate;
  /// False when the file gave no `control_points` and fprm chose the count
  /// (`default_control_points`, which does not lock for that plate).
  bool control_points_given = false;
};

/// Parses and validates a plate object found at key path `path` ("" or "plate") of `source`.
/// Throws InputError naming the file, key and value.
PlateSpec parse_plate(const nlohmann::json& object, const std::string& source,
                      const std::string& path);

/// Reads a plate file: a plate object, or a scene file whose "plate" member is used.
PlateSpec read_plate_file(const std::string& path);

/// The plate object as written into path files: the material as its three numbers, so that the
/// file reads back without the preset table; `model` only when it is not "bezier".
nlohmann::json plate_to_json(const Plate& plate);

}  // namespace fprm
