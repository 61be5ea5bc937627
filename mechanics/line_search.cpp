#include "fprm/mechanics/line_search.hpp"

#include <algorithm>
#include <cmath>

#include "fprm/mechanics/solver_tuning.hpp"

namespace fprm {

double EnergyLine::operator()(double alpha, Eigen::VectorXd* gradient) {
  energy_.set_free_coordinates(q_ + alpha * d_, scratch_);
  return energy_.evaluate(scratch_, gradient, nullptr);
}

double backtracking_step(EnergyLine& line, double energy0, double slope, double curvature,
                         double* energy_out) {
  const double bend = std::min(0.0, curvature);
  double alpha = 1.0;
  for (int trial = 0; trial < tuning::kMaxBacktracks; ++trial) {
    const double value = line(alpha);
    if (std::isfinite(value) &&
        value <= energy0 + tuning::kArmijo * alpha * (slope + 0.5 * alpha * bend)) {
      *energy_out = value;
      return alpha;
    }
    alpha *= tuning::kBacktrackFactor;
  }
  return 0.0;
}

namespace {

struct Sample {
  double alpha, value, slope;
};

// Minimizer of the quadratic through (lo.value, lo.slope) and hi.value, kept in the middle 80 %
// of the bracket so the zoom always shrinks it.
double interpolate(const Sample& lo, const Sample& hi) {
  const double width = hi.alpha - lo.alpha;
  const double denominator = 2.0 * (hi.value - lo.value - lo.slope * width);
  double alpha = lo.alpha + 0.5 * width;
  if (denominator != 0.0 && std::isfinite(denominator))
    alpha = lo.alpha - lo.slope * width * width / denominator;
  const double a = std::min(lo.alpha, hi.alpha), b = std::max(lo.alpha, hi.alpha);
  const double margin = 0.1 * (b - a);
  if (!std::isfinite(alpha) || alpha < a + margin || alpha > b - margin) alpha = 0.5 * (a + b);
  return alpha;
}

}  // namespace

double wolfe_step(EnergyLine& line, double energy0, double slope, double alpha0, double* energy_out,
                  Eigen::VectorXd* gradient_out) {
  const double c1 = tuning::kArmijo, c2 = tuning::kWolfeCurvature;
  Eigen::VectorXd gradient;
  const Eigen::VectorXd& d = line.direction();
  const auto sample = [&](double alpha) {
    const double value = line(alpha, &gradient);
    return Sample{alpha, value, gradient.dot(d)};
  };
  const auto accept = [&](const Sample& s) {
    *energy_out = s.value;
    *gradient_out = gradient;
    return s.alpha;
  };
  // Near the minimum the decrease is below the roundoff of U, so the tests allow that much
  // (the approximate Wolfe conditions of Hager & Zhang, 2005): the slope test then decides.
  const double noise = tuning::kEnergyNoise * std::abs(energy0);
  const auto sufficient = [&](const Sample& s) {
    return std::isfinite(s.value) && s.value <= energy0 + c1 * s.alpha * slope + noise;
  };

  Sample previous{0.0, energy0, slope};
  Sample lo{}, hi{};
  bool bracketed = false;
  double alpha = alpha0;
  int trials = 0;
  for (; trials < tuning::kMaxWolfeTrials; ++trials) {
    const Sample s = sample(alpha);
    if (!sufficient(s) || (trials > 0 && s.value > previous.value + noise)) {
      lo = previous, hi = s, bracketed = true;
      break;
    }
    if (std::abs(s.slope) <= -c2 * slope) return accept(s);
    if (s.slope >= 0.0) {
      lo = s, hi = previous, bracketed = true;
      break;
    }
    previous = s;
    alpha *= 2.0;
  }
  if (!bracketed) return 0.0;
  for (; trials < tuning::kMaxWolfeTrials; ++trials) {
    const Sample s = sample(interpolate(lo, hi));
    if (!sufficient(s) || s.value > lo.value + noise) {
      hi = s;
    } else {
      if (std::abs(s.slope) <= -c2 * slope) return accept(s);
      if (s.slope * (hi.alpha - lo.alpha) >= 0.0) hi = lo;
      lo = s;
    }
  }
  // Out of trials: the best point that still decreases the energy is better than nothing.
  if (lo.alpha > 0.0 && sufficient(lo)) {
    const Sample s = sample(lo.alpha);
    return accept(s);
  }
  return 0.0;
}

}  // namespace fprm
