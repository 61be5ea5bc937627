#include <algorithm>
#include <cmath>

#include "fprm/mechanics/hessian_modification.hpp"
#include "fprm/mechanics/line_search.hpp"
#include "fprm/mechanics/minimizer.hpp"
#include "fprm/mechanics/solver_tuning.hpp"

namespace fprm {

namespace {

// A first trial step moving the largest coordinate by 1e-3 L: small against every shape change
// of interest, and the Wolfe search doubles it as often as needed.
constexpr double kFirstTrialLength = 1e-3;

double first_trial(const Eigen::VectorXd& direction, double length) {
  return kFirstTrialLength * length / std::max(direction.lpNorm<Eigen::Infinity>(), 1e-300);
}

}  // namespace

MinimizerOutcome conjugate_gradient_minimize(const ElasticEnergy& energy,
                                             const MinimizerSettings& settings,
                                             ControlPoints& points) {
  const double length = energy.plate().length;
  MinimizerOutcome out;
  Eigen::VectorXd q = energy.free_coordinates_of(points);
  Eigen::VectorXd gradient, new_gradient;
  out.energy = energy.evaluate(points, &gradient, nullptr);
  Eigen::VectorXd direction = -gradient;
  bool steepest = true;
  double alpha = first_trial(direction, length);
  while (out.iterations < settings.max_iterations) {
    const bool stationary = gradient.lpNorm<Eigen::Infinity>() <= settings.gradient_tolerance;
    if (!stationary) {
      const double slope = gradient.dot(direction);
      EnergyLine line(energy, points, q, direction);
      double value = 0.0;
      const double step = wolfe_step(line, out.energy, slope, alpha, &value, &new_gradient);
      if (step > 0.0) {
        q += step * direction;
        energy.set_free_coordinates(q, points);
        out.energy = value;
        // Polak–Ribière+ (Nocedal & Wright eq. 5.45): beta = max(0, g1.(g1 - g0) / g0.g0).
        const double beta =
            std::max(0.0, new_gradient.dot(new_gradient - gradient) / gradient.squaredNorm());
        direction = beta * direction - new_gradient;
        double new_slope = new_gradient.dot(direction);
        steepest = beta == 0.0;
        if (new_slope >= 0.0) {
          direction = -new_gradient;
          new_slope = -new_gradient.squaredNorm();
          steepest = true;
        }
        // Initial step of the next search from the last one (Nocedal & Wright eq. 3.60).
        alpha = step * slope / new_slope;
        gradient.swap(new_gradient);
        ++out.iterations;
        continue;
      }
      if (!steepest) {  // restart along the steepest descent before giving up
        direction = -gradient;
        steepest = true;
        alpha = first_trial(direction, length);
        continue;
      }
    }
    // Stationary, or stalled at roundoff: a minimum, or a saddle (the straight compressed plate)
    // to leave along negative curvature.
    energy.evaluate(points, nullptr, &out.hessian);
    const HessianSpectrum spectrum(out.hessian);
    const auto escape = negative_curvature_direction(energy, spectrum, gradient);
    if (!escape) {
      out.converged = stationary;
      break;
    }
    EnergyLine line(energy, points, q, *escape);
    double value = 0.0;
    const double step = backtracking_step(line, out.energy, gradient.dot(*escape),
                                          escape->dot(out.hessian * *escape), &value);
    if (step == 0.0) break;
    q += step * *escape;
    energy.set_free_coordinates(q, points);
    out.energy = energy.evaluate(points, &gradient, nullptr);
    direction = -gradient;
    steepest = true;
    alpha = first_trial(direction, length);
    ++out.iterations;
  }
  out.gradient = gradient;
  energy.evaluate(points, nullptr, &out.hessian);
  return out;
}

}  // namespace fprm
