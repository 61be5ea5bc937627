#pragma once
// Plates the tests share.

#include "mechanics/material.hpp"
#include "mechanics/plate.hpp"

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

}  // namespace fprm::test
