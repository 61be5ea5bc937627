#include "fprm/validation/convergence_study.hpp"

#include <cmath>
#include <numbers>

#include <Eigen/QR>

namespace fprm {

namespace {

constexpr double kArcCurvature = 4.0;  // 1/m: the study arc turns kL = 2 rad

}  // namespace

std::vector<StudyGrasp> study_grasps() {
  const double k = kArcCurvature, l = 0.5;
  return {{"bent", {0.4, 0.05, 0.5}},
          {"shortened", {0.45, 0.0, 0.0}},
          {"u_turn", {0.15, 0.16, std::numbers::pi}},
          {"arc", {std::sin(k * l) / k, (1 - std::cos(k * l)) / k, k * l}}};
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

StudyPoint study_point(const Plate& plate, const Grasp& grasp, const ReferenceSolution& reference) {
  StudyPoint point;
  point.equilibrium =
      EquilibriumSolver(plate).solve(grasp, fit_to_reference(plate, grasp, reference));
  point.error = compare_with_reference(plate, point.equilibrium.control_points, reference);
  return point;
}

}  // namespace fprm
