#pragma once
/// How far a Bézier plate shape is from the high-resolution reference (docs/mechanics.md,
/// convergence study): the measure behind the default control-point count and the locking finding.

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/elastic_energy.hpp"
#include "fprm/mechanics/plate.hpp"
#include "fprm/validation/reference_model.hpp"

namespace fprm {

/// Accuracy of a Bézier midline against a reference solution of the same plate and grasp.
struct ReferenceComparison {
  /// max over the reference nodes of the distance to the Bézier point at the same fraction of arc
  /// length (each curve measured along its own length), divided by L. It bounds the Hausdorff
  /// distance from above and compares geometric shapes only: a Bézier curve of the right shape
  /// but uneven speed has no shape error (its error shows as stretching).
  double shape_error = 0.0;
  double energy_error = 0.0;         ///< |U_bezier - U_reference| / U_reference (in J if U_ref = 0)
  EnergyParts bezier_energy;         ///< J, integrated densely (independent of the solver's rule)
  double stretching_share = 0.0;     ///< of the Bézier energy, in [0, 1]
  double max_strain = 0.0;           ///< max |eps(u)| of the Bézier midline (paper eq. 1)
  double max_curvature = 0.0;        ///< max chi(u) of the Bézier midline, 1/m (paper eq. 2)
  double curvature_overshoot = 0.0;  ///< max_curvature / reference max curvature - 1
};

/// Compares the Bézier midline with control points `bezier` (2 x (n+1), n+1 = plate's count)
/// with `reference`, a solution for the same plate and grasp. The Bézier energy, strain and
/// curvature are evaluated on 4000 Simpson intervals / samples, fine enough that their own
/// quadrature error is below 1e-6 relative for n <= 50. Thread-safe.
ReferenceComparison compare_with_reference(const Plate& plate, const ControlPoints& bezier,
                                           const ReferenceSolution& reference);

}  // namespace fprm
