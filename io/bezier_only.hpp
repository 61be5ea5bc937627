#pragma once
/// The refusal of the elastica model by the parts of fprm that work with the Bézier model only:
/// the planner and what reads its paths (docs/scene-format.md, "The plate's model"). A plate of
/// the other model is bad input there, never solved with the Bézier model instead.

#include <string>

#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// Throws InputError naming `source` (a file, or ""), `key` (e.g. "plate.model") and the model
/// unless `plate`'s model is PlateModel::bezier; `user` (e.g. "fprm plan") is what refuses it.
void require_bezier_model(const Plate& plate, const std::string& source, const std::string& key,
                          const std::string& user);

}  // namespace fprm
