#include "fprm/validation/reference_model.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "fprm/validation/reference_energy.hpp"
#include "fprm/validation/sparse_newton.hpp"

namespace fprm {

namespace {

// Tuning constants of the reference solve.
constexpr double kMaxStepFraction = 0.1;       // largest node move per Newton step, fraction of L
constexpr double kStartTolerance = 1e-12;      // default-start end-point miss, fraction of L
constexpr int kStartIterations = 60;           // 2-D Newton steps for the default start
constexpr int kHermiteSamplesPerSegment = 20;  // polyline density of the Hermite fallback
// Fallback first guesses (a, b) for the default start, tried in turn after the Hermite fit:
// positive b buckles towards +x3.
constexpr std::array<std::array<double, 2>, 3> kStartGuesses = {
    {{0.0, 0.5}, {0.0, 1.5}, {0.0, 0.1}}};
constexpr int kFitSamples = 200;  // samples of the Hermite tangent angle for the (a, b) fit

/// Cumulative arc length at each point of a polyline.
/// Nodes of the chain of N equal segments whose tangent angle at segment midpoint s is
/// theta s/L + a sin(pi s/L) + b sin(2 pi s/L).
Eigen::Matrix2Xd angle_chain(const Plate& plate, const Grasp& grasp, int segments, double a,
                             double b) {
  const double l = plate.length / segments;
  Eigen::Matrix2Xd nodes(2, segments + 1);
  nodes.col(0).setZero();
  for (int i = 0; i < segments; ++i) {
    const double u = (i + 0.5) / segments;
    const double angle = grasp.theta * u + a * std::sin(std::numbers::pi * u) +
                         b * std::sin(2.0 * std::numbers::pi * u);
    nodes.col(i + 1) = nodes.col(i) + l * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  }
  return nodes;
}

/// Solves for (a, b) so that the angle chain ends at the grasp; false if Newton does not get there.
bool solve_angle_chain(const Plate& plate, const Grasp& grasp, int segments,
                       const Eigen::Vector2d& guess, Eigen::Matrix2Xd& nodes) {
  const Eigen::Vector2d target(grasp.x1, grasp.x3);
  const double l = plate.length / segments;
  Eigen::Vector2d ab = guess;
  nodes = angle_chain(plate, grasp, segments, ab[0], ab[1]);
  double miss = (nodes.col(segments) - target).norm();
  for (int it = 0; it < kStartIterations; ++it) {
    if (miss <= kStartTolerance * plate.length) return true;
    Eigen::Matrix2d jacobian = Eigen::Matrix2d::Zero();
    for (int i = 0; i < segments; ++i) {
      const double u = (i + 0.5) / segments;
      const double s1 = std::sin(std::numbers::pi * u), s2 = std::sin(2.0 * std::numbers::pi * u);
      const double angle = grasp.theta * u + ab[0] * s1 + ab[1] * s2;
      const Eigen::Vector2d normal(-std::sin(angle), std::cos(angle));
      jacobian.col(0) += l * s1 * normal;
      jacobian.col(1) += l * s2 * normal;
    }
    if (std::abs(jacobian.determinant()) < 1e-14 * plate.length * plate.length) return false;
    const Eigen::Vector2d step = jacobian.inverse() * (target - nodes.col(segments));
    // Damped: halve until the miss shrinks.
    double t = 1.0;
    for (; t > 1e-6; t *= 0.5) {
      const Eigen::Vector2d trial = ab + t * step;
      Eigen::Matrix2Xd trial_nodes = angle_chain(plate, grasp, segments, trial[0], trial[1]);
      const double trial_miss = (trial_nodes.col(segments) - target).norm();
      if (trial_miss < miss) {
        ab = trial;
        nodes = std::move(trial_nodes);
        miss = trial_miss;
        break;
      }
    }
    if (t <= 1e-6) return false;
  }
  return miss <= kStartTolerance * plate.length;
}

/// Tangent of the cubic Hermite curve of the grasp (see hermite_start) at parameter u.
Eigen::Vector2d hermite_tangent(const Plate& plate, const Grasp& grasp, double u) {
  const Eigen::Vector2d t0(plate.length, 0.0), p1(grasp.x1, grasp.x3);
  const Eigen::Vector2d t1 =
      plate.length * Eigen::Vector2d(std::cos(grasp.theta), std::sin(grasp.theta));
  return (3 * u * u - 4 * u + 1) * t0 + (6 * u - 6 * u * u) * p1 + (3 * u * u - 2 * u) * t1;
}

/// Least-squares (a, b) of the Hermite curve's unwrapped tangent angle minus theta u against
/// sin(pi u), sin(2 pi u): the angle chain closest in shape to the Bézier solver's default start,
/// so that both models start on the same branch.
Eigen::Vector2d hermite_angle_fit(const Plate& plate, const Grasp& grasp) {
  Eigen::MatrixXd basis(kFitSamples, 2);
  Eigen::VectorXd residual(kFitSamples);
  double angle = 0.0;
  Eigen::Vector2d previous = hermite_tangent(plate, grasp, 0.0);
  for (int k = 0; k < kFitSamples; ++k) {
    const double u = (k + 0.5) / kFitSamples;
    const Eigen::Vector2d t = hermite_tangent(plate, grasp, u);
    angle += std::atan2(previous.x() * t.y() - previous.y() * t.x(), previous.dot(t));
    previous = t;
    basis(k, 0) = std::sin(std::numbers::pi * u);
    basis(k, 1) = std::sin(2.0 * std::numbers::pi * u);
    residual[k] = angle - grasp.theta * u;
  }
  return (basis.transpose() * basis).inverse() * (basis.transpose() * residual);
}

/// Cubic Hermite curve from the origin (tangent L (1, 0)) to the grasp end (tangent L (cos theta,
/// sin theta)), resampled at uniform arc length.
Eigen::Matrix2Xd hermite_start(const Plate& plate, const Grasp& grasp, int segments) {
  const int samples = kHermiteSamplesPerSegment * segments + 1;
  const Eigen::Vector2d t0(plate.length, 0.0);
  const Eigen::Vector2d p1(grasp.x1, grasp.x3);
  const Eigen::Vector2d t1 =
      plate.length * Eigen::Vector2d(std::cos(grasp.theta), std::sin(grasp.theta));
  Eigen::Matrix2Xd curve(2, samples);
  for (int k = 0; k < samples; ++k) {
    const double u = static_cast<double>(k) / (samples - 1);
    const double h10 = u * (1 - u) * (1 - u), h01 = u * u * (3 - 2 * u), h11 = u * u * (u - 1);
    curve.col(k) = h10 * t0 + h01 * p1 + h11 * t1;
  }
  return resample_by_arc_length(curve, segments);
}

}  // namespace

Eigen::Matrix2Xd reference_default_start(const Plate& plate, const Grasp& grasp, int segments) {
  Eigen::Matrix2Xd nodes;
  if (grasp_reachable(plate, grasp)) {
    if (solve_angle_chain(plate, grasp, segments, hermite_angle_fit(plate, grasp), nodes))
      return nodes;
    for (const auto& guess : kStartGuesses)
      if (solve_angle_chain(plate, grasp, segments, {guess[0], guess[1]}, nodes)) return nodes;
  }
  return hermite_start(plate, grasp, segments);
}

ReferenceSolution solve_reference(const Plate& plate, const Grasp& grasp,
                                  const ReferenceOptions& options,
                                  const Eigen::Matrix2Xd* start_curve) {
  const int n = options.segments;
  const ReferenceEnergy energy(plate, grasp, n);
  Eigen::Matrix2Xd start = start_curve ? resample_by_arc_length(*start_curve, n)
                                       : reference_default_start(plate, grasp, n);

  Eigen::VectorXd orientation = Eigen::VectorXd::Zero(energy.free_coordinates());
  for (int k = 1; k < orientation.size(); k += 2) orientation[k] = 1.0;  // the x3 coordinates

  SparseNewtonOptions newton;
  newton.decrement_tolerance =
      options.decrement_tolerance * plate.bending_stiffness() / plate.length;
  newton.max_iterations = options.max_iterations;
  newton.max_step = kMaxStepFraction * plate.length;
  const SparseObjective objective = [&energy](const Eigen::VectorXd& x, Eigen::VectorXd& g,
                                              Eigen::SparseMatrix<double>* h) {
    return energy.evaluate(energy.nodes_from_free(x), g, h);
  };
  const SparseNewtonResult result = minimize_sparse_newton(
      objective, ReferenceEnergy::free_from_nodes(start), orientation, newton);

  ReferenceSolution solution;
  solution.nodes = energy.nodes_from_free(result.x);
  solution.energy = energy.parts(solution.nodes);
  solution.max_strain = energy.segment_strains(solution.nodes).cwiseAbs().maxCoeff();
  solution.max_curvature = energy.node_curvatures(solution.nodes).maxCoeff();
  solution.converged = result.converged;
  solution.stable = result.stable;
  solution.iterations = result.iterations;
  return solution;
}

}  // namespace fprm
