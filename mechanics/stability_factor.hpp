#pragma once
// The Cholesky stability test, shared by the stability verdict, the continuation's predictor and
// the Newton minimizer's last step (internal header, not installed).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <optional>

namespace fprm {

/// The Cholesky factor of the stability test at a point, or none where the shifted Hessian is not
/// positive definite.
using StabilityFactor = std::optional<Eigen::LLT<Eigen::MatrixXd>>;

/// Factors H - kEigenvalueFloor trace(H) I into `factor` (its storage reused); true if that is
/// positive definite, i.e. H is with a margin relative to its scale. As the predictor's H^-1 or a
/// Newton step's, the shift moves the result by ~1e-4 in the softest mode.
bool factor_shifted_hessian(const Eigen::MatrixXd& hessian, Eigen::LLT<Eigen::MatrixXd>& factor);

/// The same factor, none unless positive definite.
StabilityFactor stability_factor(const Eigen::MatrixXd& hessian);

}  // namespace fprm
