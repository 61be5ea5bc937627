#pragma once
/// Elastic energy of the Bézier plate (paper eqs. 1–5) and its analytic derivatives.

#include <Eigen/Core>
#include <memory>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/plate.hpp"
#include "fprm/mechanics/quadrature.hpp"

namespace fprm {

class MomentHessian;

/// The two parts of the elastic energy, J.
struct EnergyParts {
  double bending = 0.0;     ///< W L ∫ E h^3 chi^2 / (24 (1 - nu^2)) du (eq. 4)
  double stretching = 0.0;  ///< W L ∫ E h eps^2 / (2 (1 - nu^2)) du (eq. 5)
  double total() const { return bending + stretching; }
};

/// Fraction of the energy stored in stretching, in [0, 1]; 0 for a zero energy. A converged thin
/// plate stores almost nothing in stretching; a large share means membrane locking.
double stretching_share(const EnergyParts& parts);

/// U(P) = W L ∫_0^1 [E h^3 chi^2 / (24 (1 - nu^2)) + E h eps^2 / (2 (1 - nu^2))] du over the
/// midline B(u) = sum_i B_n^i(u) P_i, with eps = (|t| - L)/L (eq. 1), chi^2 = (t × t')^2 / |t|^6
/// (eq. 2, squared so it stays smooth), t = B', t' = B''. The integral is a QuadratureRule
/// (composite Simpson or Gauss–Legendre); the Bernstein derivative weights at its nodes are
/// precomputed.
///
/// Free coordinates (paper section 2.5): x1 and x3 of P_2 .. P_{n-2}, ordered all x1 first, then
/// all x3: q = (x1(P_2), ..., x1(P_{n-2}), x3(P_2), ..., x3(P_{n-2})), size 2(n-3). The x1 block
/// only enters t_x and the x3 block only t_z, which the Hessian assembly exploits.
///
/// Immutable after construction; every const method is thread-safe (per-call scratch only).
class ElasticEnergy {
 public:
  /// Composite Simpson with `simpson_intervals` intervals. Precondition: plate.control_points
  /// >= 5; simpson_intervals even and >= 2 (else throws std::invalid_argument).
  ElasticEnergy(const Plate& plate, int simpson_intervals);
  /// Any rule on [0, 1]. Precondition: plate.control_points >= 5, rule not empty, nodes and
  /// weights of equal size (else throws std::invalid_argument).
  ElasticEnergy(const Plate& plate, const QuadratureRule& rule);

  const Plate& plate() const { return plate_; }
  /// The Simpson interval count of the first constructor; 0 for a rule given explicitly.
  int simpson_intervals() const { return intervals_; }
  /// Number of quadrature nodes (the cost of an evaluation is proportional to it).
  int quadrature_nodes() const { return static_cast<int>(node_weights_.size()); }
  /// Number of control points n+1.
  int control_points() const { return plate_.control_points; }
  /// Size of q, 2(n-3).
  int free_coordinates() const { return 2 * free_points_; }

  /// Bending and stretching energy, J. `p` is 2 x (n+1).
  EnergyParts parts(const ControlPoints& p) const;

  /// U in J; optionally the gradient dU/dq (size free_coordinates(), N) and the Hessian d2U/dq2
  /// (square, N/m) over the free coordinates. Either pointer may be null.
  double evaluate(const ControlPoints& p, Eigen::VectorXd* gradient,
                  Eigen::MatrixXd* hessian) const;

  /// The rate of change of the gradient dU/dq when the control points move along `motion`
  /// (2 x (n+1), m): d/ds dU/dq (p + s motion) at s = 0, size free_coordinates(), N/m. For a
  /// motion of the fixed points only, this is the mixed derivative d2U/(dq dP) times the
  /// motion: the right-hand side of an equilibrium's sensitivity to its grasp.
  Eigen::VectorXd gradient_rate(const ControlPoints& p, const ControlPoints& motion) const;

  /// dU/dP_i for every control point, 2 x (n+1), N: column i = (dU/dx1_i, dU/dx3_i). Used for
  /// the forces at the grasped edges.
  Eigen::Matrix2Xd gradient_all(const ControlPoints& p) const;

  /// q of `p` (gather), in the order documented above.
  Eigen::VectorXd free_coordinates_of(const ControlPoints& p) const;
  /// Writes q into the free control points of `p` (scatter); the fixed ones are left alone.
  void set_free_coordinates(const Eigen::VectorXd& q, ControlPoints& p) const;

 private:
  // The one integration loop behind every public method: energy parts, and when asked the
  // gradient (over all control points or only the free ones, as x1 block then x3 block), the
  // free-coordinate Hessian and the gradient's rate along a motion.
  // `motion` and `gradient_rate` (both or neither) add the directional derivative of the free
  // gradient.
  EnergyParts integrate(const ControlPoints& p, Eigen::VectorXd* gradient, bool all_points,
                        Eigen::MatrixXd* hessian, const ControlPoints* motion = nullptr,
                        Eigen::VectorXd* gradient_rate = nullptr) const;

  Plate plate_;
  int intervals_;
  int free_points_;  // n - 3
  // Row j holds d/du B_n^i(u_j), row N + j holds d2/du2 B_n^i(u_j), i = 0..n: (2N) x (n+1), so
  // that one product with a coordinate row of the control points gives (t, t') at every node.
  Eigen::MatrixXd basis_;
  Eigen::VectorXd node_weights_;  // quadrature weights times W L, size N (nodes)
  double bending_modulus_;        // E h^3 / (24 (1 - nu^2)), J (per unit area per chi^2 in 1/m^2)
  double stretching_modulus_;     // E h / (2 (1 - nu^2)), J/m^2 (per unit area per eps^2)
  // The Hessian from moments, where it takes fewer operations than the per-node products (from
  // about 12 control points on); null otherwise.
  std::shared_ptr<const MomentHessian> moment_hessian_;
};

}  // namespace fprm
