#pragma once
/// The convergence study of docs/mechanics.md in one place: its grasps, its two ground truths and
/// how each row is computed. Used by bench/convergence, the convergence tests and the measurement
/// behind default_control_points().

#include <string>
#include <vector>

#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"
#include "fprm/validation/bezier_measures.hpp"
#include "fprm/validation/midline_gap.hpp"
#include "fprm/validation/reference_model.hpp"

namespace fprm {

struct StudyGrasp {
  std::string name;
  Grasp grasp;
};

/// The study grasps for a plate of length 0.5 m: "bent" (0.4, 0.05, 0.5), "shortened"
/// (0.45, 0, 0), "u_turn" (0.15, 0.16, pi) and "arc" (the arc of curvature 4 /m: turning 2 rad).
std::vector<StudyGrasp> study_grasps();

/// The ground truths of one plate and grasp: the exact elastica, and the reference model (an
/// extensible discretisation, O(1/N^2) from its own continuum) beside it.
struct StudyTruths {
  ReferenceSolution reference;  ///< from its default start
  /// Shot from the reference's midline, with 4000 RK4 steps: its nodes lie at the fractions of
  /// arc length midline_gap compares at (4000 against a Bézier midline, 400 against the
  /// reference), so it is never interpolated.
  ElasticaSolution exact;
  MidlineGap reference_error;  ///< the reference against the exact elastica
  /// Both describe the same equilibrium: the exact elastica converged, is stable and uncrossed,
  /// and its midline is within 1e-2 L of the reference's.
  bool same_branch = false;
};

StudyTruths study_truths(const Plate& plate, const Grasp& grasp);

/// One row of the study: the Bézier equilibrium with plate.control_points and its errors.
struct StudyPoint {
  Equilibrium equilibrium;
  BezierMeasures bezier;
  MidlineGap against_exact;      ///< the ground truth
  MidlineGap against_reference;  ///< beside it
};

/// The least-squares Bézier fit (plate.control_points points, the four grasped ones then set
/// exactly) of the reference midline, parameter u_j = j/N at node j.
ControlPoints fit_to_reference(const Plate& plate, const Grasp& grasp,
                               const ReferenceSolution& reference);

/// The Bézier equilibrium (default SolveOptions) warm-started from fit_to_reference, measured
/// against both truths. The warm start keeps the Bézier model on the truths' branch, so the row
/// measures the model (its best shape near the true one), not the basin of a default start.
StudyPoint study_point(const Plate& plate, const Grasp& grasp, const StudyTruths& truths);

}  // namespace fprm
