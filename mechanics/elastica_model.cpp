#include "fprm/mechanics/elastica_model.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "fprm/mechanics/arc_length_resampling.hpp"
#include "fprm/mechanics/elastica_shooting.hpp"

namespace fprm {

namespace {

constexpr double kPi = std::numbers::pi;

// Largest change of the shooting unknowns per Newton step: half a turn of end curvature (pi/L)
// and one Euler load (4 pi^2 B/L^2) of force, the scales on which the end point moves by ~L.
constexpr double kMaxCurvatureStep = kPi;
constexpr double kMaxForceStep = 4.0 * kPi * kPi;
// 2^-12 ~ 2e-4 of a step: a start whose Newton direction gains nothing at that length lies
// outside the basin of any equilibrium (a singular start, e.g. the straight compressed rod).
constexpr int kMaxHalvings = 12;

// The starts after the arc: theta s + c sin(k pi s) for k in kStartModes and c in
// kStartAmplitudes (rad; a buckled clamped plate turns by up to ~2 rad at x1 = 0.2 L). The
// symmetric buckle (k = 2, c > 0: towards +x3) comes first: it is the stable shape of a
// compressed plate; then the S-shapes and tilts (k = 1), then the higher modes.
constexpr std::array<int, 4> kStartModes = {2, 1, 3, 4};
constexpr std::array<double, 4> kStartAmplitudes = {1.0, 2.0, -1.0, -2.0};
static_assert(ElasticaSolver::kStarts == 1 + kStartModes.size() * kStartAmplitudes.size());
// A start shape's tangent angle is fitted by this many sine modes on this many samples.
constexpr int kFitModes = 6;
constexpr int kFitSamples = 64;
// Two equilibria are the same when their dimensionless unknowns differ by less than this
// (relative to 1 + |p|), far above the shooting tolerance and far below the distance between
// the branches of a grasp (order 1).
constexpr double kSameEquilibrium = 1e-6;
constexpr double kSameEnergy = 1e-9;  // relative: equal energies (mirror-image buckles)
// Self-crossing is tested on at most this many segments of the midline (its curvature is below
// ~20/L for admissible plates, so 128 chords follow it to ~1e-3 L).
constexpr int kCrossingSegments = 128;

const Plate& validated(const Plate& plate) {
  validate(plate);
  return plate;
}

// The unknowns (kappa(0), n1, n3) of the tangent angle theta(s) = theta_end s + sum c_k
// sin(k pi s): kappa(0) = theta'(0) and n from the moment balance theta'' = n1 sin theta - n3 cos
// theta in the least-squares sense over the samples.
Eigen::Vector3d unknowns_of_sine_series(double theta_end, const Eigen::VectorXd& c) {
  Eigen::MatrixXd a(kFitSamples, 2);
  Eigen::VectorXd b(kFitSamples);
  for (int j = 0; j < kFitSamples; ++j) {
    const double s = (j + 0.5) / kFitSamples;
    double theta = theta_end * s, second = 0.0;
    for (int k = 1; k <= c.size(); ++k) {
      theta += c[k - 1] * std::sin(k * kPi * s);
      second -= c[k - 1] * (k * kPi) * (k * kPi) * std::sin(k * kPi * s);
    }
    a(j, 0) = std::sin(theta);
    a(j, 1) = -std::cos(theta);
    b[j] = second;
  }
  const Eigen::Vector2d n = a.completeOrthogonalDecomposition().solve(b);
  double kappa0 = theta_end;
  for (int k = 1; k <= c.size(); ++k) kappa0 += c[k - 1] * k * kPi;
  return {kappa0, n[0], n[1]};
}

bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
  const auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                         const Eigen::Vector2d& r) {
    const double v = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
    return (v > 0.0) - (v < 0.0);
  };
  return orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0;
}

// An upper bound of the angle between the directions a and b, in [0, pi]: tan(phi) >= phi below
// a right angle, which spares the arctangent on the gently turning polylines of a plate.
double turn_bound(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double cosine = a.dot(b), sine = std::abs(a.x() * b.y() - a.y() * b.x());
  if (cosine > 0.0) return std::min(sine / cosine, kPi);
  return cosine == 0.0 && sine == 0.0 ? kPi : std::atan2(sine, cosine);
}

}  // namespace

bool polyline_crosses_itself(const Eigen::Matrix2Xd& curve) {
  const Eigen::Index m = curve.cols() - 1;  // segments
  if (m < 3) return false;
  // Segments i and j can only cross where the polyline turns by more than pi at the vertices
  // i+1 .. j between them: from the crossing along the polyline and back is a closed polygon,
  // whose exterior angles sum to at least 2 pi (Fenchel's theorem), and at the crossing itself
  // it turns by less than pi. So each segment is tested only against the segments beyond a half
  // turn of it. turned[k] bounds the turning at vertices 1 .. k from above.
  std::vector<double> turned(static_cast<std::size_t>(m), 0.0);
  for (Eigen::Index k = 1; k < m; ++k)
    turned[k] = turned[k - 1] +
                turn_bound(curve.col(k) - curve.col(k - 1), curve.col(k + 1) - curve.col(k));
  // The bounds' own roundoff, far below any turning that matters.
  const double half_turn = kPi * (1.0 - 1e-9);
  Eigen::Index first = 2;  // the first segment beyond a half turn of segment i: nondecreasing in i
  for (Eigen::Index i = 0; i < m; ++i) {
    first = std::max(first, i + 2);
    while (first < m && turned[first] - turned[i] <= half_turn) ++first;
    for (Eigen::Index j = first; j < m; ++j)
      if (segments_cross(curve.col(i), curve.col(i + 1), curve.col(j), curve.col(j + 1)))
        return true;
  }
  return false;
}

ElasticaSolver::ElasticaSolver(const Plate& plate, ElasticaOptions options)
    : plate_(validated(plate)), options_(options) {
  if (options_.steps < 16)
    throw InputError("", "elastica steps", std::to_string(options_.steps), "must be at least 16");
}

ElasticaSolution ElasticaSolver::shoot_from(const Grasp& grasp, Eigen::Vector3d p) const {
  const double length = plate_.length;
  const Eigen::Vector3d target(grasp.x1 / length, grasp.x3 / length, grasp.theta);
  const int steps = options_.steps;
  bool converged = false;
  int iterations = 0;
  ShootingEnd end = shoot(p, steps);
  Eigen::Vector3d residual = end.end - target;
  for (;;) {
    if (residual.lpNorm<Eigen::Infinity>() <= options_.tolerance) {
      converged = true;
      break;
    }
    if (iterations >= options_.max_iterations) break;
    ++iterations;
    const Eigen::PartialPivLU<Eigen::Matrix3d> lu(end.jacobian);
    Eigen::Vector3d step = -lu.solve(residual);
    if (!step.allFinite()) break;
    const double scale = std::max(std::abs(step[0]) / kMaxCurvatureStep,
                                  step.tail<2>().lpNorm<Eigen::Infinity>() / kMaxForceStep);
    if (scale > 1.0) step /= scale;
    bool improved = false;
    for (int halving = 0; halving <= kMaxHalvings && !improved; ++halving, step *= 0.5) {
      const ShootingEnd trial = shoot(p + step, steps);
      const Eigen::Vector3d trial_residual = trial.end - target;
      if (trial_residual.allFinite() && trial_residual.norm() < residual.norm()) {
        p += step;
        end = trial;
        residual = trial_residual;
        improved = true;
      }
    }
    if (!improved) break;
  }

  ElasticaSolution out = traced(p, converged);
  out.grasp = grasp;  // the end met it within the tolerance, or the attempt failed
  out.iterations = iterations;
  return out;
}

ElasticaSolution ElasticaSolver::traced(const Eigen::Vector3d& p, bool converged) const {
  const double length = plate_.length;
  const int steps = options_.steps;
  ElasticaSolution out;
  ShootingTrace trace;
  shoot(p, steps, &trace);
  const double b = plate_.bending_stiffness();
  out.nodes = length * trace.states.topRows<2>();
  out.angle = trace.states.row(2).transpose();
  out.curvature = trace.states.row(3).transpose() / length;
  out.grasp = Grasp{out.nodes(0, steps), out.nodes(1, steps), out.angle[steps]};
  out.force = Eigen::Vector2d(p[1], p[2]) * b / (length * length);
  out.end_moment = b * out.curvature[steps];
  out.energy = trace.energy * b / length;
  out.max_curvature = out.curvature.cwiseAbs().maxCoeff();
  out.conjugate_points = trace.conjugate_points;
  const int stride = std::max(1, steps / kCrossingSegments);
  Eigen::Matrix2Xd coarse(2, steps / stride + 1);
  for (Eigen::Index k = 0; k < coarse.cols(); ++k) coarse.col(k) = out.nodes.col(k * stride);
  coarse.col(coarse.cols() - 1) = out.nodes.col(steps);
  out.self_crossing = polyline_crosses_itself(coarse);
  out.converged = converged;
  out.stable = converged && trace.conjugate_points == 0 && trace.end_conditioning > 1e-10;
  return out;
}

Eigen::Vector3d ElasticaSolver::dimensionless(double start_curvature,
                                              const Eigen::Vector2d& force) const {
  const double length = plate_.length, b = plate_.bending_stiffness();
  const Eigen::Vector2d n = force * length * length / b;
  return {start_curvature * length, n.x(), n.y()};
}

ElasticaSolution ElasticaSolver::solve(const Grasp& grasp, double start_curvature,
                                       const Eigen::Vector2d& force) const {
  return shoot_from(grasp, dimensionless(start_curvature, force));
}

ElasticaSolution ElasticaSolver::integrate(double start_curvature,
                                           const Eigen::Vector2d& force) const {
  return traced(dimensionless(start_curvature, force), true);
}

ElasticaSolution ElasticaSolver::solve(const Grasp& grasp, const Eigen::Matrix2Xd& curve) const {
  if (curve.cols() < 8)
    throw InputError("", "start curve", std::to_string(curve.cols()) + " points",
                     "needs at least 8 points");
  const Eigen::Matrix2Xd even = resample_by_arc_length(curve, kFitSamples);
  Eigen::MatrixXd basis(kFitSamples, kFitModes);
  Eigen::VectorXd residual(kFitSamples);
  double angle = 0.0, previous = 0.0;
  for (int j = 0; j < kFitSamples; ++j) {
    const Eigen::Vector2d t = even.col(j + 1) - even.col(j);
    const double direction = std::atan2(t.y(), t.x());
    // Unwrapped: each step adds the turn from the previous chord, in (-pi, pi].
    angle = j == 0 ? direction : angle + std::remainder(direction - previous, 2.0 * kPi);
    previous = direction;
    const double s = (j + 0.5) / kFitSamples;
    for (int k = 1; k <= kFitModes; ++k) basis(j, k - 1) = std::sin(k * kPi * s);
    residual[j] = angle - grasp.theta * s;
  }
  const Eigen::VectorXd c = basis.colPivHouseholderQr().solve(residual);
  return shoot_from(grasp, unknowns_of_sine_series(grasp.theta, c));
}

Eigen::Vector3d ElasticaSolver::start(const Grasp& grasp, int index) {
  if (index == 0) return unknowns_of_sine_series(grasp.theta, Eigen::VectorXd());
  const int k = kStartModes[(index - 1) / kStartAmplitudes.size()];
  Eigen::VectorXd c = Eigen::VectorXd::Zero(k);
  c[k - 1] = kStartAmplitudes[(index - 1) % kStartAmplitudes.size()];
  return unknowns_of_sine_series(grasp.theta, c);
}

std::vector<ElasticaSolution> ElasticaSolver::equilibria(const Grasp& grasp) const {
  const double length = plate_.length, b = plate_.bending_stiffness();
  const auto unknowns = [&](const ElasticaSolution& e) {
    return Eigen::Vector3d(e.curvature[0] * length, e.force.x() * length * length / b,
                           e.force.y() * length * length / b);
  };
  std::vector<ElasticaSolution> found;
  for (int index = 0; index < ElasticaSolver::kStarts; ++index) {
    ElasticaSolution e = shoot_from(grasp, start(grasp, index));
    if (!e.converged) continue;
    const Eigen::Vector3d p = unknowns(e);
    const bool known = std::any_of(found.begin(), found.end(), [&](const ElasticaSolution& f) {
      const Eigen::Vector3d q = unknowns(f);
      return ((p - q).array().abs() <= kSameEquilibrium * (1.0 + q.array().abs())).all();
    });
    if (!known) found.push_back(std::move(e));
  }
  std::stable_sort(
      found.begin(), found.end(),
      [](const ElasticaSolution& a, const ElasticaSolution& c) { return a.energy < c.energy; });
  return found;
}

ElasticaSolution ElasticaSolver::solve(const Grasp& grasp) const {
  std::optional<ElasticaSolution> first;
  for (int index = 0; index < ElasticaSolver::kStarts; ++index) {
    ElasticaSolution e = shoot_from(grasp, start(grasp, index));
    if (e.stable && !e.self_crossing) return e;
    if (!first || (e.converged && !first->converged)) first = std::move(e);
  }
  return *first;
}

}  // namespace fprm
