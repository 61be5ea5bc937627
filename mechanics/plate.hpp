#pragma once
/// The elastic plate: a rectangle L x W x h of a linear elastic material whose midline is a
/// Bézier curve with `control_points` = n+1 control points (paper sections 2.2–2.4), or the exact
/// elastica when `model` says so.

#include <string>

#include "fprm/mechanics/material.hpp"

namespace fprm {

/// Which mechanical model gives the plate's equilibrium shapes (docs/mechanics.md): the Bézier
/// midline minimising eqs. 1–5 (the paper's model, fprm's default), or the exact inextensible
/// elastica (ElasticaSolver), whose shape reaches geometry as a dense polyline
/// (docs/mechanics.md, "The elastica's shape in geometry").
enum class PlateModel { bezier, elastica };

/// "bezier" or "elastica", the plate object's `model` value.
std::string to_string(PlateModel model);

struct Plate {
  double length = 0.0;     ///< L, m: undeformed length along x1
  double width = 0.0;      ///< W, m: extent along x2, the plate spans x2 in [-W/2, W/2]
  double thickness = 0.0;  ///< h, m
  Material material;
  int control_points = 0;  ///< n+1, >= 5 (n >= 4 leaves at least one free control point)
  PlateModel model = PlateModel::bezier;

  int degree() const { return control_points - 1; }
  /// Number of free scalar coordinates: x1 and x3 of P_2 .. P_{n-2}, i.e. 2(n-3).
  int free_coordinates() const { return 2 * (control_points - 4); }
  /// Bending stiffness of the whole width, B = E h^3 W / (12 (1 - nu^2)), N·m^2.
  double bending_stiffness() const;
  /// Membrane stiffness of the whole width, E h W / (1 - nu^2), N.
  double stretching_stiffness() const;
  /// Largest admissible curvature 2 epsilon_max / h, 1/m (paper section 3.1, curvature limit).
  double curvature_limit() const;
};

/// Throws InputError (field named, e.g. "thickness") unless every parameter is finite and
/// physical: L, W, h > 0, h < L, E > 0, 0 <= nu < 0.5, 0 < epsilon_max < 1, control_points >= 5.
void validate(const Plate& plate);

}  // namespace fprm
