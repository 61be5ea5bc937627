#include "fprm/io/bezier_only.hpp"

#include "fprm/geometry/input_error.hpp"

namespace fprm {

void require_bezier_model(const Plate& plate, const std::string& source, const std::string& key,
                          const std::string& user) {
  if (plate.model == PlateModel::bezier) return;
  throw InputError(source, key, to_string(plate.model),
                   "is not supported by " + user +
                       ", which works with the bezier model only (the elastica model is for "
                       "fprm solve, mesh, check, plan, validate, sweep and render)");
}

}  // namespace fprm
