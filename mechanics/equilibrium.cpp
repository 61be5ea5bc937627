#include "fprm/mechanics/equilibrium.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "fprm/geometry/input_error.hpp"
#include "fprm/mechanics/default_start.hpp"
#include "fprm/mechanics/minimizer.hpp"
#include "fprm/mechanics/recent_equilibria.hpp"
#include "fprm/mechanics/solver_tuning.hpp"

namespace fprm {

namespace {

const Plate& validated(const Plate& plate) {
  validate(plate);
  return plate;
}

// The rule `options` select: Gauss–Legendre `spans` x `points`, or Simpson with `intervals`.
struct SelectedQuadrature {
  bool gauss = true;
  int spans = 1, points = 0, intervals = 0;
};

SelectedQuadrature selected_quadrature(const SolveOptions& options, int control_points) {
  SelectedQuadrature rule;
  rule.gauss = options.quadrature == Quadrature::gauss_legendre && options.simpson_intervals <= 0;
  if (rule.gauss) {
    rule.spans = std::max(options.gauss_spans, 1);
    rule.points =
        options.gauss_points > 0 ? options.gauss_points : default_gauss_points(control_points);
  } else {
    rule.intervals = options.simpson_intervals > 0 ? options.simpson_intervals
                                                   : default_simpson_intervals(control_points);
  }
  return rule;
}

ElasticEnergy energy_for(const Plate& plate, const SolveOptions& options) {
  const SelectedQuadrature rule = selected_quadrature(options, plate.control_points);
  return rule.gauss ? ElasticEnergy(plate, gauss_legendre_rule(rule.spans, rule.points))
                    : ElasticEnergy(plate, rule.intervals);
}

// r such that `next` - `current` = -r (`earlier` - `current`), r > 0: the three grasps on one
// line, `current` between the other two, in the metric (x1, x3, L theta); none otherwise.
std::optional<double> step_ratio(double length, const Grasp& earlier, const Grasp& current,
                                 const Grasp& next) {
  const Eigen::Vector3d back(earlier.x1 - current.x1, earlier.x3 - current.x3,
                             length * (earlier.theta - current.theta));
  const Eigen::Vector3d ahead(next.x1 - current.x1, next.x3 - current.x3,
                              length * (next.theta - current.theta));
  const double back_squared = back.squaredNorm();
  if (!(back_squared > 0.0)) return std::nullopt;
  const double ratio = -ahead.dot(back) / back_squared;
  if (!(ratio > 0.0) || (ahead + ratio * back).norm() > tuning::kCollinearGrasps * ahead.norm())
    return std::nullopt;
  return ratio;
}

}  // namespace

int default_simpson_intervals(int control_points) { return std::max(64, 12 * control_points); }

int default_gauss_points(int control_points) {
  return tuning::kGaussPointsPerControlPoint * control_points;
}

std::string quadrature_description(const SolveOptions& options, int control_points) {
  const SelectedQuadrature rule = selected_quadrature(options, control_points);
  if (!rule.gauss) return "simpson " + std::to_string(rule.intervals);
  return "gauss-legendre " + (rule.spans > 1 ? std::to_string(rule.spans) + "x" : std::string()) +
         std::to_string(rule.points);
}

EquilibriumSolver::EquilibriumSolver(const Plate& plate, SolveOptions options)
    : plate_(validated(plate)),
      options_(options),
      energy_(energy_for(plate, options)),
      identity_(new_solver_identity()) {
  ElasticaOptions start;
  start.steps = std::max(tuning::kStartElasticaSteps, 2 * plate.control_points);
  start.tolerance = tuning::kStartElasticaTolerance;
  start_model_ = std::make_shared<const ElasticaSolver>(plate, start);
}

ControlPoints EquilibriumSolver::default_start(const Grasp& grasp) const {
  // At full extension (chord = L) the only inextensible shape is the straight one, which the
  // Hermite curve is exactly; the elastica's shooting is singular there.
  if (std::hypot(grasp.x1, grasp.x3) < plate_.length) {
    const ElasticaSolution elastica = start_model_->solve(grasp);
    if (elastica.converged) return fit_arc_length_samples(plate_, grasp, elastica.nodes);
  }
  return hermite_default_start(plate_, grasp);
}

Equilibrium EquilibriumSolver::solve(const Grasp& grasp) const {
  return solve(grasp, default_start(grasp));
}

void EquilibriumSolver::require_point_count(const ControlPoints& points) const {
  if (points.cols() != plate_.control_points)
    throw InputError("", "control_points", std::to_string(points.cols()),
                     "expected " + std::to_string(plate_.control_points) +
                         " control points (the plate's count)");
}

ControlPoints EquilibriumSolver::predicted_start(const Grasp& grasp,
                                                 const ControlPoints& warm_start,
                                                 const Grasp& warm_grasp,
                                                 const EarlierShape* earlier) const {
  bool second_order = false;
  return predict(grasp, warm_start, warm_grasp, earlier, second_order);
}

ControlPoints EquilibriumSolver::predict(const Grasp& grasp, const ControlPoints& warm_start,
                                         const Grasp& warm_grasp, const EarlierShape* earlier,
                                         bool& second_order) const {
  second_order = false;
  require_point_count(warm_start);
  ControlPoints before = warm_start;
  apply_grasp(plate_, warm_grasp, before);
  ControlPoints after = before;
  apply_grasp(plate_, grasp, after);
  const ControlPoints motion = after - before;  // nonzero at P(n-1) and Pn only
  Eigen::VectorXd gradient;
  StabilityFactor cholesky;
  if (!recall_equilibrium(identity_, before, gradient, cholesky)) {
    Eigen::MatrixXd hessian;
    energy_.evaluate(before, &gradient, &hessian);
    cholesky = stability_factor(hessian);
  }
  if (!cholesky) return after;
  const Eigen::VectorXd q = energy_.free_coordinates_of(before);
  const double longest = tuning::kMaxPredictorStep * plate_.length;
  if (earlier) {
    require_point_count(earlier->shape);
    if (const auto ratio = step_ratio(plate_.length, earlier->grasp, warm_grasp, grasp)) {
      const double r2 = *ratio * *ratio;
      ControlPoints earlier_points = earlier->shape;
      apply_grasp(plate_, earlier->grasp, earlier_points);
      ControlPoints earlier_motion = before;
      apply_grasp(plate_, earlier->grasp, earlier_motion);
      earlier_motion -= before;
      const Eigen::VectorXd start =
          (1.0 - r2) * q + r2 * energy_.free_coordinates_of(earlier_points) -
          cholesky->solve((1.0 - r2) * gradient +
                          energy_.gradient_rate(before, motion - r2 * earlier_motion));
      if ((start - q).lpNorm<Eigen::Infinity>() <= longest) {
        energy_.set_free_coordinates(start, after);
        second_order = true;
        return after;
      }
    }
  }
  Eigen::VectorXd step = -cholesky->solve(gradient + energy_.gradient_rate(before, motion));
  const double move = step.lpNorm<Eigen::Infinity>();
  if (move > longest) step *= longest / move;
  energy_.set_free_coordinates(q + step, after);
  return after;
}

Equilibrium EquilibriumSolver::solve(const Grasp& grasp, const ControlPoints& warm_start,
                                     const Grasp& warm_grasp) const {
  if (options_.method != Minimizer::newton) return solve(grasp, warm_start);
  return solve(grasp, predicted_start(grasp, warm_start, warm_grasp));
}

Equilibrium EquilibriumSolver::solve(const Grasp& grasp, const ControlPoints& warm_start,
                                     const Grasp& warm_grasp, const EarlierShape& earlier) const {
  if (options_.method != Minimizer::newton) return solve(grasp, warm_start);
  bool second_order = false;
  const ControlPoints start = predict(grasp, warm_start, warm_grasp, &earlier, second_order);
  if (!second_order) return solve(grasp, start);
  // A second-order start a little off the equilibrium can compress the plate's midline, and the
  // membrane compression then makes the Hessian there indefinite (measured on the belt at 4 mm /
  // 0.04 rad steps): the first-order start costs less than the trust-region steps from it.
  return minimize_from(grasp, start, options_.step_tolerance * plate_.length,
                       [&] { return predicted_start(grasp, warm_start, warm_grasp); });
}

Equilibrium EquilibriumSolver::solve_to_accuracy(const Grasp& grasp,
                                                 const ControlPoints& warm_start,
                                                 const Grasp& warm_grasp, double accuracy) const {
  if (options_.method != Minimizer::newton) return solve(grasp, warm_start);
  return minimize_from(grasp, predicted_start(grasp, warm_start, warm_grasp),
                       std::max(accuracy, options_.step_tolerance * plate_.length));
}

Equilibrium EquilibriumSolver::solve(const Grasp& grasp, const ControlPoints& warm_start) const {
  require_point_count(warm_start);
  return minimize_from(grasp, warm_start, options_.step_tolerance * plate_.length);
}

Equilibrium EquilibriumSolver::minimize_from(
    const Grasp& grasp, const ControlPoints& warm_start, double step_tolerance,
    const std::function<ControlPoints()>& fallback_start) const {
  Equilibrium result;
  result.grasp = grasp;
  result.control_points = warm_start;
  apply_grasp(plate_, grasp, result.control_points);

  const bool newton = options_.method == Minimizer::newton;
  MinimizerSettings settings;
  settings.max_iterations =
      options_.max_iterations > 0
          ? options_.max_iterations
          : (newton ? tuning::kNewtonMaxIterations : tuning::kConjugateGradientMaxIterations);
  const double length = plate_.length;
  settings.gradient_tolerance =
      options_.gradient_tolerance * plate_.bending_stiffness() / (length * length);
  settings.step_tolerance = step_tolerance;
  settings.fresh_hessian = !options_.chord_steps;
  if (fallback_start)
    settings.fallback_start = [&] {
      ControlPoints start = fallback_start();
      apply_grasp(plate_, grasp, start);
      return start;
    };
  MinimizerOutcome outcome =
      newton ? newton_minimize(energy_, settings, result.control_points)
             : conjugate_gradient_minimize(energy_, settings, result.control_points);
  // Both are evaluated at the result (MinimizerOutcome); the stability test's factor serves the
  // verdict and a continuation from the result.
  const StabilityFactor factor = newton ? std::move(outcome.factor)
                                 : !options_.compute_min_eigenvalue
                                     ? stability_factor(outcome.hessian)
                                     : StabilityFactor{};
  if (newton) remember_equilibrium(identity_, result.control_points, outcome.gradient, factor);

  result.energy = energy_.parts(result.control_points);
  result.converged = outcome.converged;
  result.iterations = outcome.iterations;
  result.gradient_norm = outcome.gradient.lpNorm<Eigen::Infinity>();
  if (options_.compute_min_eigenvalue) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> spectrum(outcome.hessian,
                                                                  Eigen::EigenvaluesOnly);
    const Eigen::VectorXd& lambda = spectrum.eigenvalues();
    result.min_hessian_eigenvalue = lambda[0];
    result.stable = lambda[0] > tuning::kEigenvalueFloor * lambda.cwiseAbs().maxCoeff();
  } else {
    result.min_hessian_eigenvalue = std::numeric_limits<double>::quiet_NaN();
    result.stable = factor.has_value();
  }
  return result;
}

Eigen::Vector3d EquilibriumSolver::grasp_gradient(const Equilibrium& equilibrium) const {
  const Eigen::Matrix2Xd g = energy_.gradient_all(equilibrium.control_points);
  const int n = plate_.degree();
  const double step = plate_.length / n;
  const double theta = equilibrium.grasp.theta;
  // Pn = (x1, x3) and P(n-1) = (x1 - s cos theta, x3 - s sin theta) both follow x1 and x3;
  // only P(n-1) turns with theta: dP(n-1)/dtheta = s (sin theta, -cos theta).
  const Eigen::Vector2d ends = g.col(n) + g.col(n - 1);
  return {ends.x(), ends.y(),
          step * (std::sin(theta) * g(0, n - 1) - std::cos(theta) * g(1, n - 1))};
}

}  // namespace fprm
