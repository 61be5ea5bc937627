#include "fprm/validation/sparse_newton.hpp"

#include <cholmod.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace fprm {

namespace {

// Tuning constants of the minimiser (numbers from standard practice, Nocedal & Wright ch. 3).
constexpr double kArmijo = 1e-4;           // sufficient-decrease fraction of the model decrease
constexpr int kMaxBacktracks = 50;         // step halvings before a line search gives up
constexpr double kFirstShift = 1e-10;      // first Levenberg shift, relative to max |H_ii|
constexpr double kShiftGrowth = 10.0;      // shift growth per failed factorisation
constexpr int kMaxShifts = 40;             // 1e-10 * 10^40 covers any finite Hessian
constexpr int kInverseIterations = 30;     // inverse-iteration steps for a negative-curvature mode
constexpr double kSaddleAlignment = 1e-8;  // |g·v| below this * |g| |v| counts as an exact saddle

/// Cholesky factorisation of (H + shift I) for a fixed sparsity pattern, CHOLMOD simplicial LL'.
class ShiftedCholesky {
 public:
  ShiftedCholesky() {
    cholmod_start(&common_);
    common_.print = 0;  // a non positive definite matrix is expected here, not an error to print
    common_.supernodal = CHOLMOD_SIMPLICIAL;
    common_.final_ll = 1;
  }
  ~ShiftedCholesky() {
    if (factor_) cholmod_free_factor(&factor_, &common_);
    if (matrix_) cholmod_free_sparse(&matrix_, &common_);
    cholmod_finish(&common_);
  }
  ShiftedCholesky(const ShiftedCholesky&) = delete;
  ShiftedCholesky& operator=(const ShiftedCholesky&) = delete;

  /// Loads the upper triangle of `h` (column-major, compressed). The pattern is analysed once.
  void load(const Eigen::SparseMatrix<double>& h) {
    if (matrix_) cholmod_free_sparse(&matrix_, &common_);
    size_t upper = 0;
    for (int c = 0; c < h.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(h, c); it; ++it)
        if (it.row() <= c) ++upper;
    const auto n = static_cast<size_t>(h.rows());
    matrix_ = cholmod_allocate_sparse(n, n, upper, 1, 1, 1, CHOLMOD_REAL, &common_);
    if (!matrix_) throw std::runtime_error("CHOLMOD could not allocate the Hessian");
    auto* p = static_cast<int*>(matrix_->p);
    auto* i = static_cast<int*>(matrix_->i);
    auto* x = static_cast<double*>(matrix_->x);
    int k = 0;
    for (int c = 0; c < h.outerSize(); ++c) {
      p[c] = k;
      for (Eigen::SparseMatrix<double>::InnerIterator it(h, c); it; ++it)
        if (it.row() <= c) {
          i[k] = static_cast<int>(it.row());
          x[k++] = it.value();
        }
    }
    p[h.outerSize()] = k;
    if (!factor_) factor_ = cholmod_analyze(matrix_, &common_);
    if (!factor_) throw std::runtime_error("CHOLMOD could not analyse the Hessian");
  }

  /// Factors H + shift I; false if it is not positive definite.
  bool factor(double shift) {
    double beta[2] = {shift, 0.0};
    cholmod_factorize_p(matrix_, beta, nullptr, 0, factor_, &common_);
    return common_.status == CHOLMOD_OK && factor_->minor == factor_->n;
  }

  /// (H + shift I)^-1 b with the last successful factorisation.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) {
    cholmod_dense* rhs = cholmod_allocate_dense(b.size(), 1, b.size(), CHOLMOD_REAL, &common_);
    Eigen::Map<Eigen::VectorXd>(static_cast<double*>(rhs->x), b.size()) = b;
    cholmod_dense* sol = cholmod_solve(CHOLMOD_A, factor_, rhs, &common_);
    Eigen::VectorXd out = Eigen::Map<Eigen::VectorXd>(static_cast<double*>(sol->x), b.size());
    cholmod_free_dense(&sol, &common_);
    cholmod_free_dense(&rhs, &common_);
    return out;
  }

 private:
  cholmod_common common_{};
  cholmod_sparse* matrix_ = nullptr;
  cholmod_factor* factor_ = nullptr;
};

double max_diagonal(const Eigen::SparseMatrix<double>& h) {
  double m = 0.0;
  for (int c = 0; c < h.outerSize(); ++c) m = std::max(m, std::abs(h.coeff(c, c)));
  return m > 0.0 ? m : 1.0;
}

/// Scales `d` so that its largest component is at most `limit`.
Eigen::VectorXd capped(Eigen::VectorXd d, double limit) {
  const double m = d.cwiseAbs().maxCoeff();
  if (m > limit) d *= limit / m;
  return d;
}

}  // namespace

SparseNewtonResult minimize_sparse_newton(const SparseObjective& f, Eigen::VectorXd start,
                                          const Eigen::VectorXd& orientation,
                                          const SparseNewtonOptions& options) {
  SparseNewtonResult result;
  result.x = std::move(start);
  Eigen::VectorXd g, trial_g;
  Eigen::SparseMatrix<double> h;
  result.value = f(result.x, g, &h);
  ShiftedCholesky cholesky;
  cholesky.load(h);

  // Deterministic start for inverse iteration: the orientation plus a ramp, so that it is not
  // orthogonal to the lowest mode.
  Eigen::VectorXd seed =
      orientation.normalized() + 1e-3 * Eigen::VectorXd::LinSpaced(orientation.size(), 0.0, 1.0);

  for (result.iterations = 0;; ++result.iterations) {
    result.gradient_norm = g.size() ? g.cwiseAbs().maxCoeff() : 0.0;
    const bool positive = cholesky.factor(0.0);
    Eigen::VectorXd d;
    if (positive) {
      d = -cholesky.solve(g);
      result.decrement = -0.5 * g.dot(d);
      if (result.decrement <= options.decrement_tolerance) {
        result.converged = result.stable = true;
        return result;
      }
    } else {
      result.decrement = std::numeric_limits<double>::infinity();
    }
    if (result.iterations >= options.max_iterations) return result;

    Eigen::VectorXd v = Eigen::VectorXd::Zero(g.size());
    double curvature = 0.0;  // v^T H v of the negative-curvature direction, scaled
    if (!positive) {
      double shift = kFirstShift * max_diagonal(h);
      int tries = 0;
      while (!cholesky.factor(shift)) {
        shift *= kShiftGrowth;
        if (++tries > kMaxShifts) throw std::runtime_error("sparse Newton: Hessian not finite");
      }
      d = -cholesky.solve(g);
      v = seed;
      for (int k = 0; k < kInverseIterations; ++k) v = cholesky.solve(v).normalized();
      const double rayleigh = v.dot(h * v);
      if (rayleigh < 0.0) {
        const double alignment = g.dot(v);
        const bool saddle = std::abs(alignment) <= kSaddleAlignment * g.norm();
        if (saddle ? v.dot(orientation) < 0.0 : alignment > 0.0) v = -v;
        v = capped(v / v.cwiseAbs().maxCoeff(), options.max_step);
        curvature = v.dot(h * v);
      } else {
        v.setZero();
      }
    }
    d = capped(d, options.max_step);

    // Backtracking along x + a^2 d + a v (a plain Newton line search when v = 0).
    const double model = g.dot(d) + 0.5 * curvature;
    const double linear = g.dot(v);
    bool accepted = false;
    double a = 1.0;
    for (int tries = 0; tries < kMaxBacktracks; ++tries, a *= 0.5) {
      const Eigen::VectorXd trial = result.x + a * a * d + a * v;
      const double value = f(trial, trial_g, nullptr);
      if (std::isfinite(value) && value <= result.value + kArmijo * (a * linear + a * a * model)) {
        result.x = trial;
        accepted = true;
        break;
      }
    }
    if (!accepted) return result;  // no decrease left at floating-point resolution
    result.value = f(result.x, g, &h);
    cholesky.load(h);
  }
}

}  // namespace fprm
