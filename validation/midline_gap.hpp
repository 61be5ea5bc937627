#pragma once
/// How far one plate solution is from another taken as the ground truth (docs/mechanics.md,
/// convergence study): the Bézier model, the reference model and the exact elastica are each
/// reduced to a midline, an energy and a largest curvature, and compared by these alone.

#include <Eigen/Core>

#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/plate.hpp"
#include "fprm/validation/reference_model.hpp"

namespace fprm {

/// What a solution is compared by. SI units.
struct MidlineSummary {
  /// 2 x K (K >= 2) points of the midline from the origin to the grasp end, m, dense enough that
  /// straight pieces between them follow the curve (the models' nodes, or a dense sampling).
  Eigen::Matrix2Xd nodes;
  double energy = 0.0;         ///< J
  double max_curvature = 0.0;  ///< 1/m
};

MidlineSummary summary_of(const ReferenceSolution& reference);
MidlineSummary summary_of(const ElasticaSolution& exact);

/// The errors of a solution against a ground truth of the same plate and grasp.
struct MidlineGap {
  /// (U - U_truth) / U_truth, signed; divided by 1e-12 B/L instead where U_truth is below that
  /// (a straight, unloaded plate stores only roundoff).
  double energy_error = 0.0;
  /// max distance of the two midlines at equal fractions of arc length (each measured along its
  /// own length), over L. It bounds the Hausdorff distance from above and compares geometric
  /// shapes only: a curve of the right shape but uneven speed has no shape error.
  double shape_error = 0.0;
  double curvature_error = 0.0;  ///< max curvature / the truth's max curvature - 1
};

/// `model` against `truth`, both of `plate`. The midlines are compared at as many equal fractions
/// of arc length as the coarser one has points: where the finer one's segment count is a multiple
/// of the coarser one's, neither is interpolated between its points. Thread-safe.
MidlineGap midline_gap(const Plate& plate, const MidlineSummary& model,
                       const MidlineSummary& truth);

}  // namespace fprm
