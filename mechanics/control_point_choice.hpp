#pragma once
/// The number of Bézier control points fprm uses when a plate file gives none: a count that does
/// not lock for that plate (docs/plate-format.md, docs/mechanics.md).

#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// The default control-point count n+1 for `plate`, a function of its slenderness L/h only
/// (`plate.control_points` is ignored). Membrane locking of the Bézier model grows like (L/h)^2
/// while the polynomial's speed error falls geometrically with the degree, so the count needed
/// grows only with log(L/h). The table is the measurement of docs/mechanics.md (bench/convergence,
/// thickness sweep): the smallest count whose energy error against the reference model is below
/// 0.1 % on every study grasp — ten times inside the 1 % the tests demand:
///   L/h <= 750: 14,  <= 30 000: 16,  above: 18 (measured from L/h = 25 to 2e5).
/// Paper-model files that ask for 8 or 10 points get them; this is only the default.
/// Precondition: length and thickness positive.
int default_control_points(const Plate& plate);

}  // namespace fprm
