#pragma once
// Plates the tests share.

#include "fprm/mechanics/material.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm::test {

/// The bundled spring-steel belt (meshes/plates/spring_steel_belt.json): L 0.5 m, W 0.06 m,
/// h 0.5 mm, with fprm's default 16 control points for it unless asked otherwise.
inline Plate spring_steel_belt(int control_points = 16) {
  Plate plate;
  plate.length = 0.5;
  plate.width = 0.06;
  plate.thickness = 5e-4;
  plate.material = *material_preset("spring_steel");
  plate.control_points = control_points;
  return plate;
}

/// 1 m x 0.1 m x 1 mm steel (E 200 GPa, nu 0.3, elastic-limit strain 1e-2), L/h = 1000, at
/// fprm's default 16 control points: the plate of the compressive-grasp checks.
inline Plate steel_strip() { return Plate{1.0, 0.1, 1e-3, Material{200e9, 0.3, 1e-2, ""}, 16}; }

}  // namespace fprm::test
