#pragma once
/// A Bézier plate shape measured densely, to be compared with a ground truth (docs/mechanics.md,
/// convergence study): the measure behind the default control-point count and the locking finding.

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/elastic_energy.hpp"
#include "fprm/mechanics/plate.hpp"
#include "fprm/validation/midline_gap.hpp"

namespace fprm {

/// A Bézier midline's energy, strain and curvature, integrated and sampled densely (independent
/// of the solver's quadrature).
struct BezierMeasures {
  /// 4001 points at equal steps of the parameter u, the dense energy (J) and max chi(u) (1/m,
  /// paper eq. 2): what midline_gap compares with a ground truth.
  MidlineSummary midline;
  EnergyParts energy;             ///< J
  double stretching_share = 0.0;  ///< of the energy, in [0, 1]
  double max_strain = 0.0;        ///< max |eps(u)| (paper eq. 1)
};

/// Measures the Bézier midline with control points `bezier` (2 x (n+1)) of `plate` (its own
/// control-point count is replaced by n+1) on 4000 Simpson intervals / samples, fine enough that
/// their own quadrature error is below 1e-6 relative for n <= 50. Thread-safe.
BezierMeasures measure_bezier(const Plate& plate, const ControlPoints& bezier);

}  // namespace fprm
