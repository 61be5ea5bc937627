#include "fprm/validation/convergence_study.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/QR>

namespace fprm {

namespace {

constexpr double kArcCurvature = 4.0;  // 1/m: the study arc turns kL = 2 rad
// RK4 steps of the exact elastica: a multiple of the reference's 400 segments and equal to the
// dense Bézier sampling's 4000 intervals (see StudyTruths::exact).
constexpr int kExactSteps = 4000;
// Largest distance (over L) of the two truths' midlines that still counts as one equilibrium:
// above the reference's own gap (measured below 5e-3 L even at L/h = 25, extensibility
// included), below the 0.1 L and more that separate distinct equilibria of a study grasp.
constexpr double kSameBranchGap = 1e-2;

}  // namespace

std::vector<StudyGrasp> study_grasps() {
  const double k = kArcCurvature, l = 0.5;
  return {{"bent", {0.4, 0.05, 0.5}},
          {"shortened", {0.45, 0.0, 0.0}},
          {"u_turn", {0.15, 0.16, std::numbers::pi}},
          {"arc", {std::sin(k * l) / k, (1 - std::cos(k * l)) / k, k * l}}};
}

StudyTruths study_truths(const Plate& plate, const Grasp& grasp) {
  StudyTruths truths;
  truths.reference = solve_reference(plate, grasp);
  ElasticaOptions options;
  options.steps = kExactSteps;
  truths.exact = ElasticaSolver(plate, options).solve(grasp, truths.reference.nodes);
  truths.reference_error =
      midline_gap(plate, summary_of(truths.reference), summary_of(truths.exact));
  truths.same_branch = truths.exact.stable && !truths.exact.self_crossing &&
                       truths.reference_error.shape_error < kSameBranchGap;
  return truths;
}

ControlPoints fit_to_reference(const Plate& plate, const Grasp& grasp,
                               const ReferenceSolution& reference) {
  const int n = plate.degree();
  const Eigen::Index nodes = reference.nodes.cols();
  Eigen::MatrixXd basis(nodes, n + 1);
  for (Eigen::Index j = 0; j < nodes; ++j)
    basis.row(j) = bernstein_basis(n, static_cast<double>(j) / (nodes - 1)).transpose();
  ControlPoints points = basis.colPivHouseholderQr().solve(reference.nodes.transpose()).transpose();
  apply_grasp(plate, grasp, points);
  return points;
}

StudyPoint study_point(const Plate& plate, const Grasp& grasp, const StudyTruths& truths) {
  StudyPoint point;
  point.equilibrium =
      EquilibriumSolver(plate).solve(grasp, fit_to_reference(plate, grasp, truths.reference));
  point.bezier = measure_bezier(plate, point.equilibrium.control_points);
  point.against_exact = midline_gap(plate, point.bezier.midline, summary_of(truths.exact));
  point.against_reference = midline_gap(plate, point.bezier.midline, summary_of(truths.reference));
  return point;
}

}  // namespace fprm
