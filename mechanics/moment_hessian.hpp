#pragma once
/// The Hessian of a Bézier energy over its free coordinates from weighted moments of the node
/// Hessians (docs/mechanics.md, "The Hessian from moments"), for ElasticEnergy.
///
/// The energy is ∫ e(t, t') du with t = B', t' = B'' of a degree-n Bézier curve. Its Hessian block
/// for free points I, K is a sum over node-variable pairs of ∫ k(u) D_I(u) D'_K(u) du, where k is
/// an entry of the node Hessian and D, D' are the derivatives of the Bernstein polynomials
/// B_n^I, B_n^K. These derivatives are differences of Bernstein polynomials of degree n-1 (first)
/// and n-2 (second), and a product of two Bernstein polynomials is a multiple of one of the
/// summed degree. So every entry is a short combination of the moments ∫ k(u) u^l (1-u)^(d-l) du
/// (d = 2n-2, 2n-3 or 2n-4): ten functions k, about 2n moments each, instead of a product over
/// every pair of free points at every node.

#include <Eigen/Core>
#include <array>
#include <vector>

namespace fprm {

/// The node-Hessian entries the assembly needs, in the node variables v = (t_x, t'_x, t_z,
/// t'_z) of ElasticEnergy: column c of a node's row is the entry kNodeHessianEntries[c].
inline constexpr int kNodeHessianColumns = 10;
/// Entries (row, column) of the symmetric 4 x 4 node Hessian: first x first-derivative pairs
/// (t t), then first x second (t t'), then second x second (t' t').
inline constexpr std::array<std::array<int, 2>, kNodeHessianColumns> kNodeHessianEntries = {{
    {0, 0},
    {2, 2},
    {2, 0},  // t t: x x, z z, z x
    {0, 1},
    {2, 3},
    {2, 1},
    {3, 0},  // t t': x x', z z', z x', z' x
    {1, 1},
    {3, 3},
    {3, 1},  // t' t': x' x', z' z', z' x'
}};

/// Built once per (degree, quadrature rule); immutable, so thread-safe.
class MomentHessian {
 public:
  /// `degree` n >= 4 (5 or more control points); `nodes` u_j in [0, 1] with `weights` w_j (the
  /// integral's own factors included).
  MomentHessian(int degree, const std::vector<double>& nodes, const Eigen::VectorXd& weights);

  /// Multiply-adds of assemble() for this degree and node count, to choose between it and the
  /// per-node products; infinite where a moment weight u^l (1-u)^(d-l) of a node inside (0, 1)
  /// underflows double precision (high degrees), so that assemble() is not used there.
  double operations() const;

  /// `node_hessian` (nodes x kNodeHessianColumns, column-major): the node Hessians' entries,
  /// without the quadrature weight. Writes the (2(n-3))^2 Hessian over the free coordinates
  /// (x1 block, then x3 block), exactly symmetric.
  void assemble(Eigen::Ref<const Eigen::MatrixXd> node_hessian, Eigen::MatrixXd& hessian) const;

 private:
  int free_points_;  // n - 3
  bool representable_ = true;
  // w_j u_j^l (1-u_j)^(d-l) for d = 2n-2, l = 0..d: row l, column j.
  Eigen::MatrixXd moments_;
  // The combination of moments each entry of a Hessian block takes, for the pairs (t t),
  // (t t'), (t' t), (t t') + (t' t) and (t' t') of the entry's row and column variables.
  std::array<std::vector<double>, 5> tables_;
};

}  // namespace fprm
