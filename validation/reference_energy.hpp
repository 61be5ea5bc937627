#pragma once
/// Elastic energy of the high-resolution reference model: a discrete elastica of N straight
/// segments of rest length l = L/N along the plate midline, with the same energy density as the
/// Bézier model (paper eqs. 3–5, integrated over the undeformed plate):
///   stretching  U_s = (S/2) sum_i (|e_i| - l)^2 / l,          S = E h W / (1 - nu^2),
///   bending     U_b = (B/2) sum_j (phi_j / lambda_j)^2 lbar_j, B = E h^3 W / (12 (1 - nu^2)),
/// where e_i = x_{i+1} - x_i, phi_j is the turning angle at node j, lbar_j its share of the rest
/// length (l at interior nodes, l/2 at the two ends) and lambda_j the same share of the deformed
/// length ((|e_{j-1}| + |e_j|)/2, |e_0|/2, |e_{N-1}|/2). phi_j / lambda_j is the geometric
/// curvature, as chi of eq. 2 is, so both models have the same continuum limit also when the
/// plate stretches. At the ends phi_0 is the angle from the
/// clamped tangent (1, 0) to e_0 and phi_N the angle from e_{N-1} to (cos theta, sin theta), so
/// the clamps act at the nodes x_0 = (0, 0) and x_N = (x1, x3) themselves. With this split a
/// polygon of constant turning angle carries exactly the bending energy B k^2 L / 2 of the arc.

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "fprm/mechanics/elastic_energy.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// The discrete elastica energy for one plate and one grasp. Nodes are a 2 x (N+1) matrix, column
/// j = (x1, x3) of node j in metres; nodes 0 and N are fixed by the grasp, the free coordinates
/// are the 2(N-1) entries of nodes 1..N-1 in column-major order. Immutable; thread-safe for
/// concurrent const use.
class ReferenceEnergy {
 public:
  /// Precondition: segments >= 2, plate valid (mechanics/plate.hpp `validate`).
  ReferenceEnergy(const Plate& plate, const Grasp& grasp, int segments);

  int segments() const { return segments_; }
  double segment_length() const { return rest_length_; }
  int free_coordinates() const { return 2 * (segments_ - 1); }

  /// The two energy parts of a node set, J (any positions, not only equilibria).
  EnergyParts parts(const Eigen::Matrix2Xd& nodes) const;

  /// Total energy, its gradient with respect to the free coordinates (N) and, if `hessian` is not
  /// null, the Hessian (N/m, symmetric, both triangles stored, banded: each node couples to the
  /// two nodes on either side).
  double evaluate(const Eigen::Matrix2Xd& nodes, Eigen::VectorXd& gradient,
                  Eigen::SparseMatrix<double>* hessian) const;

  /// Nodes with the grasp's fixed end nodes and the given free coordinates.
  Eigen::Matrix2Xd nodes_from_free(const Eigen::VectorXd& free) const;
  /// The free coordinates of a node set (its columns 1..N-1).
  static Eigen::VectorXd free_from_nodes(const Eigen::Matrix2Xd& nodes);

  /// Membrane strain (|e_i| - l) / l of each segment, paper eq. 1.
  Eigen::VectorXd segment_strains(const Eigen::Matrix2Xd& nodes) const;
  /// Curvature |phi_j| / lambda_j at each node, 1/m (the discrete paper eq. 2).
  Eigen::VectorXd node_curvatures(const Eigen::Matrix2Xd& nodes) const;

 private:
  int segments_;
  double rest_length_;
  double bending_stiffness_;
  double stretching_stiffness_;
  Eigen::Vector2d end_point_;
  Eigen::Vector2d end_tangent_;
};

}  // namespace fprm
