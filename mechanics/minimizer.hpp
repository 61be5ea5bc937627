#pragma once
// Common settings and outcome of the equilibrium minimizers (internal header, not installed).

#include <Eigen/Core>
#include <functional>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/elastic_energy.hpp"
#include "fprm/mechanics/stability_factor.hpp"

namespace fprm {

/// Absolute stopping rules, derived from SolveOptions by EquilibriumSolver.
struct MinimizerSettings {
  int max_iterations = 0;
  double gradient_tolerance = 0.0;  ///< N: stop when max |dU/dq| is at most this
  double step_tolerance = 0.0;      ///< m: Newton only, stop when the Newton step is this short
  /// Newton only: true evaluates the Hessian at every iterate (no chord steps).
  bool fresh_hessian = false;
  /// Newton only: if set and the Hessian at the start is not positive definite, the iteration
  /// starts again from the shape this returns (its four fixed points set), once.
  std::function<ControlPoints()> fallback_start;
};

/// What a minimizer returns besides the control points it moved; the gradient and the Hessian
/// are those of the final point (the Hessian decides its stability), so the caller need not
/// evaluate them again.
struct MinimizerOutcome {
  int iterations = 0;
  bool converged = false;
  double energy = 0.0;
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
  /// Newton only: the stability test's factor of that Hessian (stability_factor()).
  StabilityFactor factor;
};

/// Newton's method: at a positive-definite Hessian the Newton step (Cholesky) with a
/// backtracking Armijo line search, short steps taken whole with chord follow-ups; at an
/// indefinite one a trust-region step from the eigendecomposition with a deterministic
/// negative-curvature escape. `points` holds the start (its four fixed control points already
/// set) and receives the result.
MinimizerOutcome newton_minimize(const ElasticEnergy& energy, const MinimizerSettings& settings,
                                 ControlPoints& points);

/// The paper's method (section 2.5): nonlinear conjugate gradients, Polak–Ribière+ with a strong
/// Wolfe line search, restarted along a negative-curvature direction when it stops at a saddle.
MinimizerOutcome conjugate_gradient_minimize(const ElasticEnergy& energy,
                                             const MinimizerSettings& settings,
                                             ControlPoints& points);

}  // namespace fprm
