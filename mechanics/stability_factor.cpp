#include "fprm/mechanics/stability_factor.hpp"

#include "fprm/mechanics/solver_tuning.hpp"

namespace fprm {

bool factor_shifted_hessian(const Eigen::MatrixXd& hessian, Eigen::LLT<Eigen::MatrixXd>& factor) {
  const double shift = tuning::kEigenvalueFloor * hessian.trace();
  if (!(shift > 0.0)) return false;
  Eigen::MatrixXd shifted = hessian;
  shifted.diagonal().array() -= shift;
  factor.compute(shifted);
  return factor.info() == Eigen::Success;
}

StabilityFactor stability_factor(const Eigen::MatrixXd& hessian) {
  Eigen::LLT<Eigen::MatrixXd> factor(hessian.rows());
  if (!factor_shifted_hessian(hessian, factor)) return std::nullopt;
  return factor;
}

}  // namespace fprm
