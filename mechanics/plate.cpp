#include "fprm/mechanics/plate.hpp"

#include <cmath>
#include <sstream>

#include "fprm/geometry/input_error.hpp"

namespace fprm {

namespace {

std::string text(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

void require(bool ok, const char* field, double value, const char* reason) {
  if (!ok) throw InputError("", field, text(value), reason);
}

}  // namespace

std::string to_string(PlateModel model) {
  return model == PlateModel::elastica ? "elastica" : "bezier";
}

double Plate::bending_stiffness() const {
  const double nu = material.poisson_ratio;
  return material.youngs_modulus * thickness * thickness * thickness * width /
         (12.0 * (1.0 - nu * nu));
}

double Plate::stretching_stiffness() const {
  const double nu = material.poisson_ratio;
  return material.youngs_modulus * thickness * width / (1.0 - nu * nu);
}

double Plate::curvature_limit() const { return 2.0 * material.yield_strain / thickness; }

void validate(const Plate& plate) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(positive(plate.length), "length", plate.length, "must be a positive number of metres");
  require(positive(plate.width), "width", plate.width, "must be a positive number of metres");
  require(positive(plate.thickness), "thickness", plate.thickness,
          "must be a positive number of metres");
  require(plate.thickness < plate.length, "thickness", plate.thickness,
          "must be smaller than the length (a plate is thin)");
  require(positive(plate.material.youngs_modulus), "youngs_modulus", plate.material.youngs_modulus,
          "must be a positive number of pascals");
  const double nu = plate.material.poisson_ratio;
  require(std::isfinite(nu) && nu >= 0.0 && nu < 0.5, "poisson_ratio", nu, "must be in [0, 0.5)");
  const double yield = plate.material.yield_strain;
  require(std::isfinite(yield) && yield > 0.0 && yield < 1.0, "yield_strain", yield,
          "must be in (0, 1)");
  require(plate.control_points >= 5, "control_points", plate.control_points,
          "must be at least 5 (n >= 4, so that one control point is free)");
}

}  // namespace fprm
