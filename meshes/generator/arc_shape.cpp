#include "meshes/generator/arc_shape.hpp"

#include <Eigen/QR>
#include <cmath>

namespace fprm::meshgen {

namespace {

double rounded(double value, double step) { return std::round(value / step) * step; }

}  // namespace

Grasp arc_grasp(double length, double turning) {
  const double radius = length / turning;
  return {rounded(radius * std::sin(turning), 1e-4),
          rounded(radius * (1.0 - std::cos(turning)), 1e-4), rounded(turning, 1e-4)};
}

ControlPoints arc_control_points(const Plate& plate, const Grasp& grasp, double turning) {
  const int n = plate.degree();
  ControlPoints points = ControlPoints::Zero(2, n + 1);
  apply_grasp(plate, grasp, points);
  const int free = n - 3;  // P_2 .. P_{n-2}
  constexpr int kSamples = 200;
  Eigen::MatrixXd basis_free(kSamples, free);
  Eigen::MatrixXd rhs(kSamples, 2);
  const double radius = plate.length / turning;
  for (int j = 0; j < kSamples; ++j) {
    const double u = static_cast<double>(j) / (kSamples - 1);
    const Eigen::VectorXd basis = bernstein_basis(n, u);
    const Eigen::Vector2d target(radius * std::sin(turning * u),
                                 radius * (1.0 - std::cos(turning * u)));
    Eigen::Vector2d fixed_part = Eigen::Vector2d::Zero();
    for (int i : {0, 1, n - 1, n}) fixed_part += basis[i] * points.col(i);
    rhs.row(j) = (target - fixed_part).transpose();
    basis_free.row(j) = basis.segment(2, free).transpose();
  }
  const Eigen::MatrixXd solution = basis_free.colPivHouseholderQr().solve(rhs);
  points.middleCols(2, free) = solution.transpose();
  return points;
}

}  // namespace fprm::meshgen
