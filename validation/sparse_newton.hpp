#pragma once
/// Sparse Newton minimisation with line search on a sparse symmetric Hessian, factored by
/// SuiteSparse CHOLMOD (kept out of this header). Used by the reference model; generic over the
/// objective.

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>

namespace fprm {

/// Returns f(x), writes the gradient (size of x) and, if the pointer is not null, the full
/// symmetric Hessian (both triangles; only the upper one is read).
using SparseObjective = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient,
                                             Eigen::SparseMatrix<double>* hessian)>;

struct SparseNewtonOptions {
  /// Stop when the Hessian is positive definite and the Newton decrement g^T H^-1 g / 2 (the
  /// energy a full Newton step would still gain) is at most this, in units of f.
  double decrement_tolerance = 1e-14;
  int max_iterations = 200;
  /// Largest |component| of one step, in units of x; keeps line searches inside the region where
  /// the objective's angle branches are valid.
  double max_step = 1.0;
};

struct SparseNewtonResult {
  Eigen::VectorXd x;
  double value = 0.0;
  double decrement = 0.0;      ///< g^T H^-1 g / 2 at x when H was positive definite, else +inf
  double gradient_norm = 0.0;  ///< max |g_i| at x
  bool converged = false;
  bool stable = false;  ///< the Hessian at x is positive definite (a Cholesky factor exists)
  int iterations = 0;
};

/// Minimises `f` from `start` by Newton steps with backtracking line search. Where the Hessian is
/// not positive definite it is shifted by lambda I (lambda grown tenfold until CHOLMOD factors it,
/// Levenberg style) and a direction of negative curvature v is found by inverse iteration with the
/// shifted factor; the step then follows the curve x + a^2 d + a v (Moré–Sorensen), so saddles such
/// as a straight compressed plate are escaped. The sign of v makes it descend (g·v < 0); where
/// g·v vanishes (an exact saddle) it is the one with v·orientation > 0, which makes the escape
/// deterministic. Returns the last iterate; `converged` says whether the tolerance was met at a
/// positive-definite point.
SparseNewtonResult minimize_sparse_newton(const SparseObjective& f, Eigen::VectorXd start,
                                          const Eigen::VectorXd& orientation,
                                          const SparseNewtonOptions& options);

}  // namespace fprm
