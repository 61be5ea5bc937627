#pragma once
// Line searches along q + alpha d over the free coordinates (internal header, not installed).

#include <Eigen/Core>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/elastic_energy.hpp"

namespace fprm {

/// The energy restricted to the line q + alpha d; `scratch` carries the fixed control points.
class EnergyLine {
 public:
  EnergyLine(const ElasticEnergy& energy, const ControlPoints& fixed, const Eigen::VectorXd& q,
             const Eigen::VectorXd& d)
      : energy_(energy), scratch_(fixed), q_(q), d_(d) {}
  /// U(q + alpha d); with `gradient`, also dU/dq there.
  double operator()(double alpha, Eigen::VectorXd* gradient = nullptr);
  const Eigen::VectorXd& direction() const { return d_; }

 private:
  const ElasticEnergy& energy_;
  ControlPoints scratch_;
  const Eigen::VectorXd& q_;
  const Eigen::VectorXd& d_;
};

/// Largest alpha in {1, 1/2, 1/4, ...} with U(alpha) <= U0 + c1 alpha (slope + alpha/2 min(0,
/// curvature)) — Armijo, with the second-order term that lets a step along negative curvature
/// from a critical point (slope 0) qualify. Returns 0 if none within kMaxBacktracks; the energy at
/// the accepted alpha goes to `energy_out`.
double backtracking_step(EnergyLine& line, double energy0, double slope, double curvature,
                         double* energy_out);

/// A step meeting the strong Wolfe conditions (c1 = kArmijo, c2 = kWolfeCurvature) by bracketing
/// and safeguarded quadratic interpolation (Nocedal & Wright, algorithms 3.5 and 3.6), starting
/// from `alpha0`. Returns 0 on failure; energy and gradient at the step go to the out-arguments.
double wolfe_step(EnergyLine& line, double energy0, double slope, double alpha0, double* energy_out,
                  Eigen::VectorXd* gradient_out);

}  // namespace fprm
