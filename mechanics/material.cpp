#include "fprm/mechanics/material.hpp"

#include <array>

namespace fprm {

namespace {

// Values are typical handbook figures; yield strain = yield stress / E.
// - aluminum (6061-T6): E = 69 GPa, nu = 0.33, yield 276 MPa -> 4.0e-3 (ASM Handbook Vol. 2).
//   The paper's footnote says "E = 74 MPa" for aluminium: a unit slip for 74 GPa.
// - spring_steel (AISI 1075/1095 hardened): E = 200 GPa, nu = 0.29, yield ~1.2 GPa -> 6.0e-3
//   (ASM Handbook Vol. 1; the value the mechanics issue's locking study uses).
// - stainless_steel (AISI 301 full hard): E = 193 GPa, nu = 0.29, yield ~965 MPa -> 5.0e-3.
// - titanium (Ti-6Al-4V): E = 114 GPa, nu = 0.34, yield 880 MPa -> 7.7e-3.
const std::array<Material, 4> kPresets = {{
    {69e9, 0.33, 4.0e-3, "aluminum"},
    {200e9, 0.29, 6.0e-3, "spring_steel"},
    {193e9, 0.29, 5.0e-3, "stainless_steel"},
    {114e9, 0.34, 7.7e-3, "titanium"},
}};

}  // namespace

std::optional<Material> material_preset(std::string_view name) {
  for (const Material& material : kPresets)
    if (material.name == name) return material;
  if (name == "aluminium") return material_preset("aluminum");
  return std::nullopt;
}

std::vector<std::string> material_preset_names() {
  std::vector<std::string> names;
  for (const Material& material : kPresets) names.push_back(material.name);
  return names;
}

}  // namespace fprm
