#pragma once
/// The exact planar elastica: an inextensible Kirchhoff rod of length L and bending stiffness
/// B = D W, D = E h^3 / (12 (1 - nu^2)), clamped at the origin with tangent (1, 0) and at the
/// grasp (x1, x3) with tangent (cos theta, sin theta) (docs/mechanics.md, "The exact elastica").
/// Equilibria are found by shooting on the three unknowns of the start (the curvature there and
/// the constant internal force), their stability by conjugate points (the Jacobi equation).

#include <Eigen/Core>
#include <vector>

#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

struct ElasticaOptions {
  /// Classical Runge–Kutta steps over the length. The end point's error is O(steps^-4):
  /// measured against the elliptic-integral solution of the clamped buckle at x1 = 0.2 L
  /// (curvatures up to 16/L), 512 steps are within 1e-9 L; arcs are exact to roundoff.
  int steps = 512;
  /// The end must meet the grasp to this fraction of L (and the end tangent to this many rad).
  double tolerance = 1e-11;
  /// Damped Newton iterations of one shooting.
  int max_iterations = 60;
};

/// One equilibrium of the elastica. SI units.
struct ElasticaSolution {
  Grasp grasp;
  /// steps + 1 points at equal arc length s = k L / steps, column = (x1, x3), m; the first at the
  /// origin.
  Eigen::Matrix2Xd nodes;
  Eigen::VectorXd angle;      ///< tangent angle at the nodes, rad (unwrapped, 0 at s = 0)
  Eigen::VectorXd curvature;  ///< theta'(s) at the nodes, 1/m
  /// The constant internal force, N: what the second gripper exerts on the plate (the plate
  /// pushes the gripper with -force). By the envelope theorem it is dU/d(x1, x3).
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
  double end_moment = 0.0;     ///< B theta'(L), N·m: dU/d(theta of the grasp)
  double energy = 0.0;         ///< (B/2) integral of theta'^2 ds, J
  double max_curvature = 0.0;  ///< max |theta'|, 1/m
  /// Conjugate points in (0, L]: the number of independent shape changes that lower the energy
  /// (0 for a stable equilibrium).
  int conjugate_points = 0;
  bool converged = false;  ///< the end meets the grasp within ElasticaOptions::tolerance
  /// converged, no conjugate point in (0, L], and the end not conjugate itself.
  bool stable = false;
  bool self_crossing = false;  ///< the midline crosses itself
  int iterations = 0;
};

/// Solves the elastica for one plate. Immutable; const methods are thread-safe.
class ElasticaSolver {
 public:
  /// Throws InputError if the plate is not valid.
  explicit ElasticaSolver(const Plate& plate, ElasticaOptions options = {});

  const Plate& plate() const { return plate_; }
  const ElasticaOptions& options() const { return options_; }

  /// The equilibrium reached by shooting from the start curvature (1/m) and internal force (N).
  ElasticaSolution solve(const Grasp& grasp, double start_curvature,
                         const Eigen::Vector2d& force) const;
  /// The equilibrium whose start curvature (1/m) and internal force (N) are these, without
  /// shooting: one integration of the initial-value problem, whose end is the grasp
  /// (x1(L), x3(L), theta(L), theta unwrapped). converged is true by construction, iterations 0;
  /// stability, self-crossing, curvature and the end wrench are decided as by solve().
  ElasticaSolution integrate(double start_curvature, const Eigen::Vector2d& force) const;
  /// The equilibrium reached from a start shape: `curve` (2 x K, K >= 8) is any polyline from the
  /// origin towards the grasp (e.g. a Bézier midline, sampled); its tangent angle is fitted by a
  /// sine series from which the start curvature and force follow (the moment balance in the
  /// least-squares sense).
  ElasticaSolution solve(const Grasp& grasp, const Eigen::Matrix2Xd& curve) const;

  /// The distinct equilibria reached from the starts (see start()), ordered by energy. Only
  /// converged ones are kept; two are the same when their start curvature and force agree to 1e-6
  /// of their scales. The whole set is not guaranteed to be every equilibrium of the grasp, but it
  /// holds every one these modes lead to.
  std::vector<ElasticaSolution> equilibria(const Grasp& grasp) const;

  /// The default equilibrium: the first stable, non-self-crossing one reached from the starts
  /// in their order (see start()), so a compressed plate buckles towards +x3 (the convention of the
  /// Bézier solver). If there is none, the first converged one (stable = false), or the last
  /// attempt (converged = false).
  ElasticaSolution solve(const Grasp& grasp) const;

  /// Shooting start `index` (0 .. 16; dimensionless kappa(0) L, n L^2 / B) of a grasp: 0 the
  /// arc theta s/L, then theta s/L + c sin(k pi s/L) for the modes k = 2, 1, 3, 4 of the
  /// clamped rod, each at c = 1, 2, -1, -2 rad; the tangent angle is converted to the unknowns by
  /// kappa(0) = theta'(0) and the moment balance in the least-squares sense.
  static Eigen::Vector3d start(const Grasp& grasp, int index);
  static constexpr int kStarts = 17;

 private:
  ElasticaSolution shoot_from(const Grasp& grasp, Eigen::Vector3d p) const;
  /// The solution recorded along one integration from the dimensionless unknowns p, its grasp
  /// the end reached; stable only if `converged`.
  ElasticaSolution traced(const Eigen::Vector3d& p, bool converged) const;
  /// (kappa(0) L, n L^2 / B) of a start curvature (1/m) and force (N).
  Eigen::Vector3d dimensionless(double start_curvature, const Eigen::Vector2d& force) const;

  Plate plate_;
  ElasticaOptions options_;
};

/// Whether the polyline `curve` (2 x K) crosses itself: two non-adjacent segments intersect.
bool polyline_crosses_itself(const Eigen::Matrix2Xd& curve);

}  // namespace fprm
