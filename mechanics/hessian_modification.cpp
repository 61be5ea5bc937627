#include "fprm/mechanics/hessian_modification.hpp"

#include <algorithm>
#include <cmath>

#include "fprm/mechanics/solver_tuning.hpp"

namespace fprm {

double eigenvalue_floor(const HessianSpectrum& spectrum) {
  return tuning::kEigenvalueFloor * spectrum.eigenvalues().cwiseAbs().maxCoeff();
}

std::optional<Eigen::VectorXd> negative_curvature_direction(const ElasticEnergy& energy,
                                                            const HessianSpectrum& spectrum,
                                                            const Eigen::VectorXd& gradient) {
  const Eigen::VectorXd& lambda = spectrum.eigenvalues();  // ascending
  const double floor = eigenvalue_floor(spectrum);
  if (lambda[0] >= -floor) return std::nullopt;
  const Eigen::MatrixXd& v = spectrum.eigenvectors();

  const int m = energy.free_coordinates() / 2;
  const Eigen::VectorXd mid = bernstein_basis(energy.plate().degree(), 0.5);
  Eigen::VectorXd lift = Eigen::VectorXd::Zero(2 * m);
  lift.tail(m) = mid.segment(2, m);  // d B_x3(1/2) / d x3(P_i), i = 2 .. n-2

  Eigen::VectorXd direction = Eigen::VectorXd::Zero(lift.size());
  for (int i = 0; i < lambda.size() && lambda[i] < -floor; ++i)
    direction += v.col(i).dot(lift) * v.col(i);
  // A projection below 1e-6 of the lift is roundoff of an exactly antisymmetric eigenspace.
  if (direction.norm() <= 1e-6 * lift.norm()) {
    direction = v.col(0);
    Eigen::Index largest = 0;
    direction.cwiseAbs().maxCoeff(&largest);
    if (direction[largest] < 0.0) direction = -direction;
  }
  direction /= direction.cwiseAbs().maxCoeff();
  // Only a clear uphill slope (beyond roundoff of a gradient that vanishes by symmetry) flips it.
  if (direction.dot(gradient) > 1e-8 * gradient.norm() * direction.norm()) direction = -direction;
  return direction * (tuning::kEscapeStepLength * energy.plate().length);
}

}  // namespace fprm
