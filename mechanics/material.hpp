#pragma once
/// Linear elastic materials (paper section 2.4) and named presets.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fprm {

/// Isotropic linear elastic material. SI units.
struct Material {
  double youngs_modulus = 0.0;  ///< E, Pa
  double poisson_ratio = 0.0;   ///< nu, dimensionless, in [0, 0.5)
  double yield_strain = 0.0;    ///< epsilon_max: the elastic-limit strain, dimensionless
  std::string name;             ///< preset name, or empty for user-given values
};

/// The preset called `name` ("aluminum", "spring_steel", ...), or nothing if unknown.
std::optional<Material> material_preset(std::string_view name);

/// Names of every preset, in a stable order (for help texts and error messages).
std::vector<std::string> material_preset_names();

}  // namespace fprm
