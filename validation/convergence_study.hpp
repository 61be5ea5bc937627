#pragma once
/// The convergence study of docs/mechanics.md in one place: its grasps and how each row is
/// computed. Used by bench/convergence, the convergence tests and the measurement
/// behind default_control_points().

#include <string>
#include <vector>

#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"
#include "fprm/validation/reference_comparison.hpp"
#include "fprm/validation/reference_model.hpp"

namespace fprm {

struct StudyGrasp {
  std::string name;
  Grasp grasp;
};

/// The study grasps for a plate of length 0.5 m (issue 2): "bent" (0.4, 0.05, 0.5), "shortened"
/// (0.45, 0, 0), "u_turn" (0.15, 0.16, pi) and "arc" (the arc of curvature 4 /m: turning 2 rad).
std::vector<StudyGrasp> study_grasps();

/// One row of the study: the Bézier equilibrium with plate.control_points and its errors.
struct StudyPoint {
  Equilibrium equilibrium;
  ReferenceComparison error;
};

/// The least-squares Bézier fit (plate.control_points points, the four grasped ones then set
/// exactly) of the reference midline, parameter u_j = j/N at node j.
ControlPoints fit_to_reference(const Plate& plate, const Grasp& grasp,
                               const ReferenceSolution& reference);

/// The Bézier equilibrium (default SolveOptions) warm-started from fit_to_reference, compared with
/// `reference`. The warm start keeps the Bézier model on the reference's branch, so the row
/// measures the model (its best shape near the true one), not the basin of a default start.
StudyPoint study_point(const Plate& plate, const Grasp& grasp, const ReferenceSolution& reference);

}  // namespace fprm
