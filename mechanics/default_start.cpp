#include "fprm/mechanics/default_start.hpp"

#include <Eigen/QR>
#include <cmath>

namespace fprm {

ControlPoints elevate_degree(const ControlPoints& points) {
  const int k = static_cast<int>(points.cols()) - 1;
  ControlPoints out(2, k + 2);
  out.col(0) = points.col(0);
  out.col(k + 1) = points.col(k);
  for (int i = 1; i <= k; ++i) {
    const double a = static_cast<double>(i) / (k + 1);
    out.col(i) = a * points.col(i - 1) + (1.0 - a) * points.col(i);
  }
  return out;
}

ControlPoints hermite_default_start(const Plate& plate, const Grasp& grasp) {
  const double third = plate.length / 3.0;
  ControlPoints points(2, 4);
  points.col(0) << 0.0, 0.0;
  points.col(1) << third, 0.0;
  points.col(2) << grasp.x1 - third * std::cos(grasp.theta),
      grasp.x3 - third * std::sin(grasp.theta);
  points.col(3) << grasp.x1, grasp.x3;
  while (points.cols() < plate.control_points) points = elevate_degree(points);
  // Elevation keeps the end tangents, so this only removes roundoff in P1 and P(n-1).
  apply_grasp(plate, grasp, points);
  return points;
}

ControlPoints fit_arc_length_samples(const Plate& plate, const Grasp& grasp,
                                     const Eigen::Matrix2Xd& samples) {
  const int n = plate.degree();
  const Eigen::Index k = samples.cols() - 1;
  ControlPoints points = ControlPoints::Zero(2, n + 1);
  apply_grasp(plate, grasp, points);
  Eigen::MatrixXd free_basis(k + 1, n - 3);
  Eigen::MatrixXd rhs = samples.transpose();
  for (Eigen::Index j = 0; j <= k; ++j) {
    const Eigen::VectorXd basis = bernstein_basis(n, static_cast<double>(j) / k);
    free_basis.row(j) = basis.segment(2, n - 3).transpose();
    for (const int i : {0, 1, n - 1, n}) rhs.row(j) -= basis[i] * points.col(i).transpose();
  }
  points.middleCols(2, n - 3) = free_basis.colPivHouseholderQr().solve(rhs).transpose();
  return points;
}

}  // namespace fprm
