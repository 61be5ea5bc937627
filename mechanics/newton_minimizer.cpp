#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <utility>

#include "fprm/mechanics/hessian_modification.hpp"
#include "fprm/mechanics/line_search.hpp"
#include "fprm/mechanics/minimizer.hpp"
#include "fprm/mechanics/solver_tuning.hpp"

namespace fprm {

namespace {

// The trust-region step of Moré & Sorensen from the eigendecomposition H = V diag(lambda) V^T:
// d(mu) = -V diag(1 / (lambda + mu)) V^T g with mu >= max(0, -lambda_min) chosen so that
// |d| = radius (or mu = 0 if the Newton step of a convex model fits). In the "hard case" (g has
// no component along the most negative modes, as at the straight compressed plate) the step is
// completed along the deterministic negative-curvature direction up to the radius.
Eigen::VectorXd trust_region_step(const ElasticEnergy& energy, const HessianSpectrum& spectrum,
                                  const Eigen::VectorXd& gradient, double radius) {
  const Eigen::VectorXd& lambda = spectrum.eigenvalues();
  const Eigen::MatrixXd& v = spectrum.eigenvectors();
  const Eigen::VectorXd gamma = v.transpose() * gradient;
  const double floor = eigenvalue_floor(spectrum);
  const auto step_at = [&](double mu) -> Eigen::VectorXd {
    return -(v * gamma.cwiseQuotient((lambda.array() + mu).matrix()));
  };
  const double mu_low = std::max(0.0, -lambda[0]) + std::max(floor, 1e-300);
  Eigen::VectorXd step = step_at(mu_low);
  if (step.norm() <= radius) {
    if (lambda[0] >= -floor) return step;  // the (regularized) Newton step fits
    if (const auto escape = negative_curvature_direction(energy, spectrum, gradient)) {
      // Hard case: go to the boundary along the escape direction, tau >= 0 solving
      // |step + tau e| = radius.
      const Eigen::VectorXd e = escape->normalized();
      const double b = step.dot(e), c = step.squaredNorm() - radius * radius;
      const double tau = -b + std::sqrt(b * b - c);
      return step + tau * e;
    }
    return step;
  }
  // |d(mu)| decreases monotonically in mu; bisect (geometrically) for |d| in [0.9, 1] radius.
  double lo = mu_low, hi = mu_low + gradient.norm() / radius + lambda.cwiseAbs().maxCoeff();
  for (int i = 0; i < 100; ++i) {
    const double mu = std::sqrt(lo * hi);
    step = step_at(mu);
    const double length = step.norm();
    if (length > radius) {
      lo = mu;
    } else if (length < 0.9 * radius) {
      hi = mu;
    } else {
      return step;
    }
  }
  return step_at(hi);
}

}  // namespace

MinimizerOutcome newton_minimize(const ElasticEnergy& energy, const MinimizerSettings& settings,
                                 ControlPoints& points) {
  const double length = energy.plate().length;
  const double short_step = tuning::kFullStepLength * length;
  const double longest_step = tuning::kMaxTrustRadius * length;
  MinimizerOutcome out;
  Eigen::VectorXd q = energy.free_coordinates_of(points);
  out.energy = energy.evaluate(points, &out.gradient, &out.hessian);
  Eigen::LLT<Eigen::MatrixXd> cholesky(q.size());
  HessianSpectrum spectrum(q.size());
  ControlPoints trial_points = points;
  Eigen::VectorXd step, trial_gradient;
  Eigen::MatrixXd trial_hessian;
  double radius = tuning::kInitialTrustRadius * length;
  // After a short Newton step the Hessian is kept (chord steps: its change over such a step is
  // negligible for the next one, and the gradient alone costs a fraction of the Hessian). It is
  // evaluated again where the iteration stops, so the result is judged by its own Hessian.
  bool hessian_current = true;
  bool convex = false;
  // At a Hessian evaluated to judge a stop, the stability test's factor (stability_factor.hpp)
  // serves the last step too, so the verdict needs no factorization of its own. Elsewhere Newton
  // steps at any positive-definite Hessian.
  bool judging_stop = false, judged = false;
  bool may_fall_back = static_cast<bool>(settings.fallback_start);
  for (;;) {
    // At a positive-definite Hessian: the Newton step with a backtracking (Armijo) line search.
    // Else: the trust-region step from the eigendecomposition, which escapes saddles.
    if (hessian_current) {
      judged = judging_stop && factor_shifted_hessian(out.hessian, cholesky);
      judging_stop = false;
      if (!judged) cholesky.compute(out.hessian);
      convex = judged || cholesky.info() == Eigen::Success;
      if (!convex && out.iterations == 0 && may_fall_back) {
        points = settings.fallback_start();
        may_fall_back = false;
        q = energy.free_coordinates_of(points);
        out.energy = energy.evaluate(points, &out.gradient, &out.hessian);
        continue;
      }
    }
    if (convex) {
      step = -cholesky.solve(out.gradient);
      const double move = step.lpNorm<Eigen::Infinity>();
      const bool stop = out.gradient.lpNorm<Eigen::Infinity>() <= settings.gradient_tolerance ||
                        move <= settings.step_tolerance;
      if (!hessian_current && (stop || move > short_step)) {
        // At the result (its stability verdict and last step are the fresh Hessian's), or out
        // of the chord regime.
        energy.evaluate(points, nullptr, &out.hessian);
        hessian_current = true;
        judging_stop = stop;
        continue;
      }
      if (stop) {
        out.converged = true;
        break;
      }
      if (out.iterations >= settings.max_iterations) break;
      ++out.iterations;
      // Short Newton steps are taken on trust: the iteration is quadratic there and the energy
      // change they predict is below the roundoff of U, so a decrease test would be noise.
      if (move <= short_step) {
        const double before = out.gradient.lpNorm<Eigen::Infinity>();
        q += step;
        energy.set_free_coordinates(q, points);
        out.energy = energy.evaluate(points, &out.gradient, nullptr);
        // A chord step that reduces the gradient by less than kChordContraction means the kept
        // Hessian is too stale: a fresh one restores quadratic convergence.
        hessian_current = settings.fresh_hessian || out.gradient.lpNorm<Eigen::Infinity>() >
                                                        tuning::kChordContraction * before;
        if (hessian_current) energy.evaluate(points, nullptr, &out.hessian);
        continue;
      }
      // A long step: the quadratic model may overshoot (stretching is stiff and nonlinear in
      // the control points), so backtrack until the energy decreases enough. Steps beyond
      // longest_step are scaled down first, since such a move is no longer a shape of this plate.
      if (move > longest_step) step *= longest_step / move;
      EnergyLine line(energy, points, q, step);
      double trial_energy = 0.0;
      const double alpha =
          backtracking_step(line, out.energy, out.gradient.dot(step), 0.0, &trial_energy);
      if (alpha == 0.0) break;  // no decrease along the Newton direction: stalled at roundoff
      q += alpha * step;
      energy.set_free_coordinates(q, points);
      out.energy = energy.evaluate(points, &out.gradient, &out.hessian);
      hessian_current = true;
      continue;
    }
    if (out.iterations >= settings.max_iterations) break;
    ++out.iterations;
    spectrum.compute(out.hessian);
    step = trust_region_step(energy, spectrum, out.gradient, radius);
    energy.set_free_coordinates(q + step, trial_points);
    const double predicted = out.gradient.dot(step) + 0.5 * step.dot(out.hessian * step);
    const double trial_energy = energy.evaluate(trial_points, &trial_gradient, &trial_hessian);
    const double ratio = (trial_energy - out.energy) / std::min(predicted, -1e-300);
    const bool finite = std::isfinite(trial_energy);
    if (!finite || ratio < 0.25) {
      radius = 0.25 * std::min(radius, step.norm());
    } else if (ratio > 0.75 && step.norm() >= 0.8 * radius) {
      radius = std::min(2.0 * radius, longest_step);
    }
    if (finite && ratio > tuning::kAcceptRatio) {
      q += step;
      points = trial_points;
      out.energy = trial_energy;
      out.gradient.swap(trial_gradient);
      out.hessian.swap(trial_hessian);
    } else if (radius < 1e-15 * length) {
      break;  // no model step decreases the energy: stalled at roundoff
    }
  }
  if (!hessian_current) energy.evaluate(points, nullptr, &out.hessian);  // the iteration cap
  // A converged stop judged on the shifted factor has the stability test's factor already.
  out.factor = out.converged && judged ? StabilityFactor(std::move(cholesky))
                                       : stability_factor(out.hessian);
  return out;
}

}  // namespace fprm
