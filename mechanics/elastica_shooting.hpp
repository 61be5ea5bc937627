#pragma once
// The initial-value problem of the planar elastica and its linearization, integrated by RK4
// (internal header of the elastica model, not installed; docs/mechanics.md, "The exact elastica").
//
// Dimensionless throughout: arc length s in [0, 1] (units of L), positions in units of L, the
// curvature kappa = theta' in units of 1/L and the internal force n in units of B / L^2. The
// unknowns of the shooting are p = (kappa(0), n1, n3); the rod starts at the origin with tangent
// angle 0 and obeys
//   x' = cos theta, z' = sin theta, theta' = kappa, kappa' = n1 sin theta - n3 cos theta,
// the moment balance B theta'' + t x n = 0 of an inextensible Kirchhoff rod whose part beyond s
// pulls on the part before it with the constant force n (no distributed load).

#include <Eigen/Core>

namespace fprm {

/// The end of one integration: (x(1), z(1), theta(1)) and its derivative with respect to p.
struct ShootingEnd {
  Eigen::Vector3d end;
  Eigen::Matrix3d jacobian;  ///< d end / d p, columns kappa(0), n1, n3
};

/// What a recorded integration adds: the states at the steps + 1 nodes s = k / steps, the
/// energy and the conjugate points.
struct ShootingTrace {
  Eigen::Matrix<double, 4, Eigen::Dynamic> states;  ///< rows x, z, theta, kappa
  double energy = 0.0;                              ///< integral of kappa^2 / 2 ds, units B / L
  /// Sign changes in (0, 1] of det d(theta, x, z)(s) / d p, the Jacobi determinant of the
  /// constrained problem: each is a conjugate point, and their number is the count of unstable
  /// directions (Morse index) of a nondegenerate equilibrium.
  int conjugate_points = 0;
  /// |det| at s = 1 over the product of its column norms (0: the end is itself conjugate, a
  /// fold of the grasp-to-equilibrium map).
  double end_conditioning = 0.0;
};

/// Integrates from p with `steps` classical Runge–Kutta steps; with `trace`, records it.
ShootingEnd shoot(const Eigen::Vector3d& p, int steps, ShootingTrace* trace = nullptr);

}  // namespace fprm
