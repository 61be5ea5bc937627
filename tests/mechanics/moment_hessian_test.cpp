#include "fprm/mechanics/moment_hessian.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/quadrature.hpp"

namespace fprm {
namespace {

// The Hessian as the per-node sum it stands for: sum_j w_j J_j^T K_j J_j, J_j mapping the free
// coordinates to the node variables (t_x, t'_x, t_z, t'_z) through the Bernstein derivatives.
Eigen::MatrixXd per_node_sum(int degree, const QuadratureRule& rule,
                             const Eigen::MatrixXd& node_hessian) {
  const int m = degree - 3;
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(2 * m, 2 * m);
  for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
    const Eigen::VectorXd first = bernstein_basis(degree, rule.nodes[j], 1);
    const Eigen::VectorXd second = bernstein_basis(degree, rule.nodes[j], 2);
    Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(4, 2 * m);
    for (int i = 0; i < m; ++i) {
      jacobian(0, i) = first[i + 2];
      jacobian(1, i) = second[i + 2];
      jacobian(2, m + i) = first[i + 2];
      jacobian(3, m + i) = second[i + 2];
    }
    Eigen::Matrix4d k;
    for (int c = 0; c < kNodeHessianColumns; ++c) {
      const auto [row, column] = kNodeHessianEntries[c];
      k(row, column) = k(column, row) = node_hessian(static_cast<Eigen::Index>(j), c);
    }
    h += rule.weights[j] * jacobian.transpose() * k * jacobian;
  }
  return h;
}

TEST(MomentHessian, EntriesAreTheTenOfASymmetricFourByFour) {
  Eigen::Matrix4i seen = Eigen::Matrix4i::Zero();
  for (const auto& [row, column] : kNodeHessianEntries) {
    ++seen(row, column);
    if (row != column) ++seen(column, row);
  }
  EXPECT_EQ(seen, Eigen::Matrix4i::Ones());
}

// Random node Hessians (entries of either sign and of scales 1e-6 to 1e6, like the bending and
// stretching parts) on the solver's Gauss rule, a composite one and Simpson's, whose end nodes
// sit at u = 0 and 1, up to degree 38, the highest whose moments the solver's rule represents:
// the moments give the per-node sum to roundoff, exactly symmetric.
TEST(MomentHessian, GivesThePerNodeSumOnEveryRule) {
  std::mt19937 engine(7);
  std::uniform_real_distribution<double> value(-1.0, 1.0);
  std::uniform_int_distribution<int> scale(-6, 6);
  for (int degree = 4; degree <= 38; ++degree) {
    const std::vector<QuadratureRule> rules = {gauss_legendre_rule(1, 3 * (degree + 1)),
                                               gauss_legendre_rule(2 * (degree + 1), 4),
                                               simpson_rule(12 * (degree + 1))};
    for (const QuadratureRule& rule : rules) {
      const Eigen::Index nodes = static_cast<Eigen::Index>(rule.nodes.size());
      Eigen::MatrixXd node_hessian(nodes, kNodeHessianColumns);
      for (Eigen::Index j = 0; j < nodes; ++j)
        for (int c = 0; c < kNodeHessianColumns; ++c)
          node_hessian(j, c) = value(engine) * std::pow(10.0, scale(engine));
      const MomentHessian moments(degree, rule.nodes,
                                  Eigen::Map<const Eigen::VectorXd>(rule.weights.data(), nodes));
      ASSERT_TRUE(std::isfinite(moments.operations())) << "degree " << degree;
      Eigen::MatrixXd h;
      moments.assemble(node_hessian, h);
      const Eigen::MatrixXd expected = per_node_sum(degree, rule, node_hessian);
      ASSERT_EQ(h.rows(), expected.rows());
      EXPECT_LE((h - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
          << "degree " << degree << ", " << nodes << " nodes";
      EXPECT_EQ(h, h.transpose()) << "degree " << degree;
    }
  }
}

TEST(MomentHessian, RefusesDegreesWhoseMomentsUnderflow) {
  const int degree = 400;
  const QuadratureRule rule = gauss_legendre_rule(1, 3 * (degree + 1));
  const MomentHessian moments(
      degree, rule.nodes,
      Eigen::Map<const Eigen::VectorXd>(rule.weights.data(),
                                        static_cast<Eigen::Index>(rule.weights.size())));
  EXPECT_TRUE(std::isinf(moments.operations()));
  EXPECT_THROW(MomentHessian(3, rule.nodes, Eigen::VectorXd::Ones(rule.weights.size())),
               std::invalid_argument);
}

}  // namespace
}  // namespace fprm
