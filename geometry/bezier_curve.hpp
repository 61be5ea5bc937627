#pragma once
/// Planar Bézier curves (paper section 2.2): the midline of the plate in the x1–x3 plane.

#include <Eigen/Core>

#include "fprm/geometry/eigen_alignment.hpp"

namespace fprm {

/// Control points of a planar curve: column i is (x1, x3) of P_i, for i = 0..n (metres).
using ControlPoints = Eigen::Matrix2Xd;

/// Values of the order-`order` derivative of the n+1 Bernstein polynomials B_n^i at u, so that
/// d^k B/du^k (u) = sum_i out[i] P_i. `order` 0 gives B_n^i(u) themselves; orders above n give
/// zeros. Exact at u = 0 and u = 1. Precondition: n >= 0, order >= 0, u in [0, 1].
Eigen::VectorXd bernstein_basis(int n, double u, int order = 0);

/// Points of the Bézier curve with control points `points` (2 x (k+1), k >= 0) at `samples`
/// uniform parameters u_j = j/(samples-1) (u = 0 for a single sample), as a 2 x samples matrix.
/// The Bernstein values of all samples are built together by the triangular recurrence (stable
/// at any degree, exact at the ends), without a per-point allocation: the curve sampling of the
/// self-contact and elastic-limit checks runs on every equilibrium the planner solves.
Eigen::Matrix2Xd sample_bezier(const Eigen::Matrix2Xd& points, int samples);

/// A planar Bézier curve of degree n = control_points().cols() - 1 (>= 1).
/// Immutable value type; thread-safe for concurrent const use.
class BezierCurve {
 public:
  explicit BezierCurve(ControlPoints control_points);

  int degree() const { return static_cast<int>(control_points_.cols()) - 1; }
  const ControlPoints& control_points() const { return control_points_; }

  /// B(u) (order 0) or its derivative d^k B/du^k (order k), as (x1, x3).
  Eigen::Vector2d evaluate(double u, int order = 0) const;

  /// Points B(u_j) at `samples` uniform parameters u_j = j/(samples-1), as a 2 x samples matrix.
  Eigen::Matrix2Xd sample(int samples) const;

 private:
  ControlPoints control_points_;
};

}  // namespace fprm
