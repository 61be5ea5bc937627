#include "fprm/validation/reference_energy.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace fprm {

namespace {

using Matrix2 = Eigen::Matrix2d;
using Vector2 = Eigen::Vector2d;

double cross(const Vector2& a, const Vector2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Gradient of the direction angle atan2(e_y, e_x) of a vector e.
Vector2 angle_gradient(const Vector2& e) { return Vector2(-e.y(), e.x()) / e.squaredNorm(); }

/// Hessian of the direction angle atan2(e_y, e_x) of a vector e.
Matrix2 angle_hessian(const Vector2& e) {
  const double r4 = e.squaredNorm() * e.squaredNorm();
  const double xy = 2.0 * e.x() * e.y();
  const double d = e.y() * e.y() - e.x() * e.x();
  Matrix2 h;
  h << xy, d, d, -xy;
  return h / r4;
}

/// Sums local gradients and Hessians over nodes 0..N into the free coordinates (nodes 1..N-1).
class Assembler {
 public:
  Assembler(int segments, Eigen::VectorXd& gradient, bool with_hessian)
      : segments_(segments), gradient_(gradient), with_hessian_(with_hessian) {
    gradient_.setZero(2 * (segments - 1));
    if (with_hessian) triplets_.reserve(static_cast<size_t>(36) * (segments + 1));
  }

  /// `nodes[k]` is the node of local block k; `g` has 2 entries per local node, `h` 2 x 2 blocks.
  template <int K>
  void add(const std::array<int, K>& nodes, const Eigen::Matrix<double, 2 * K, 1>& g,
           const Eigen::Matrix<double, 2 * K, 2 * K>& h) {
    for (int a = 0; a < K; ++a) {
      if (!is_free(nodes[a])) continue;
      gradient_.segment<2>(offset(nodes[a])) += g.template segment<2>(2 * a);
      if (!with_hessian_) continue;
      for (int b = 0; b < K; ++b) {
        if (!is_free(nodes[b])) continue;
        for (int r = 0; r < 2; ++r)
          for (int c = 0; c < 2; ++c)
            triplets_.emplace_back(offset(nodes[a]) + r, offset(nodes[b]) + c,
                                   h(2 * a + r, 2 * b + c));
      }
    }
  }

  void finish(Eigen::SparseMatrix<double>& hessian) const {
    const int n = 2 * (segments_ - 1);
    hessian.resize(n, n);
    hessian.setFromTriplets(triplets_.begin(), triplets_.end());
  }

 private:
  bool is_free(int node) const { return node > 0 && node < segments_; }
  static int offset(int node) { return 2 * (node - 1); }

  int segments_;
  Eigen::VectorXd& gradient_;
  bool with_hessian_;
  std::vector<Eigen::Triplet<double>> triplets_;
};

}  // namespace

ReferenceEnergy::ReferenceEnergy(const Plate& plate, const Grasp& grasp, int segments)
    : segments_(segments),
      rest_length_(plate.length / segments),
      bending_stiffness_(plate.bending_stiffness()),
      stretching_stiffness_(plate.stretching_stiffness()),
      end_point_(grasp.x1, grasp.x3),
      end_tangent_(std::cos(grasp.theta), std::sin(grasp.theta)) {
  if (segments < 2) throw std::invalid_argument("ReferenceEnergy: need at least 2 segments");
}

Eigen::Matrix2Xd ReferenceEnergy::nodes_from_free(const Eigen::VectorXd& free) const {
  Eigen::Matrix2Xd nodes(2, segments_ + 1);
  nodes.col(0).setZero();
  nodes.middleCols(1, segments_ - 1) = free.reshaped(2, segments_ - 1);
  nodes.col(segments_) = end_point_;
  return nodes;
}

Eigen::VectorXd ReferenceEnergy::free_from_nodes(const Eigen::Matrix2Xd& nodes) {
  return nodes.middleCols(1, nodes.cols() - 2).reshaped();
}

Eigen::VectorXd ReferenceEnergy::segment_strains(const Eigen::Matrix2Xd& nodes) const {
  Eigen::VectorXd strains(segments_);
  for (int i = 0; i < segments_; ++i)
    strains[i] = ((nodes.col(i + 1) - nodes.col(i)).norm() - rest_length_) / rest_length_;
  return strains;
}

Eigen::VectorXd ReferenceEnergy::node_curvatures(const Eigen::Matrix2Xd& nodes) const {
  Eigen::VectorXd curvatures(segments_ + 1);
  const Vector2 start_tangent(1.0, 0.0);
  for (int j = 0; j <= segments_; ++j) {
    const bool a_moves = j > 0, b_moves = j < segments_;
    const Vector2 a = a_moves ? Vector2(nodes.col(j) - nodes.col(j - 1)) : start_tangent;
    const Vector2 b = b_moves ? Vector2(nodes.col(j + 1) - nodes.col(j)) : end_tangent_;
    const double deformed = 0.5 * ((a_moves ? a.norm() : 0.0) + (b_moves ? b.norm() : 0.0));
    curvatures[j] = std::abs(std::atan2(cross(a, b), a.dot(b))) / deformed;
  }
  return curvatures;
}

EnergyParts ReferenceEnergy::parts(const Eigen::Matrix2Xd& nodes) const {
  EnergyParts parts;
  const Eigen::VectorXd strains = segment_strains(nodes);
  parts.stretching = 0.5 * stretching_stiffness_ * rest_length_ * strains.squaredNorm();
  const Eigen::VectorXd curvatures = node_curvatures(nodes);
  for (int j = 0; j <= segments_; ++j) {
    const double share = (j == 0 || j == segments_) ? 0.5 * rest_length_ : rest_length_;
    parts.bending += 0.5 * bending_stiffness_ * curvatures[j] * curvatures[j] * share;
  }
  return parts;
}

double ReferenceEnergy::evaluate(const Eigen::Matrix2Xd& nodes, Eigen::VectorXd& gradient,
                                 Eigen::SparseMatrix<double>* hessian) const {
  Assembler assembler(segments_, gradient, hessian != nullptr);
  double energy = 0.0;
  const double l = rest_length_;

  // Stretching of segment i between nodes i and i+1: (S/2) (r - l)^2 / l with r = |e_i|.
  const Matrix2 identity = Matrix2::Identity();
  for (int i = 0; i < segments_; ++i) {
    const Vector2 e = nodes.col(i + 1) - nodes.col(i);
    const double r = e.norm();
    const double k = stretching_stiffness_ / l;
    energy += 0.5 * k * (r - l) * (r - l);
    const Vector2 u = e / r;
    const Vector2 ge = k * (r - l) * u;
    const Matrix2 he = k * (u * u.transpose() + (r - l) / r * (identity - u * u.transpose()));
    // Fixed-size blocks, not the comma initializer: its dynamic blocks let GCC 12 warn, wrongly,
    // of a read past `ge` when it vectorizes with AVX (-Warray-bounds).
    Eigen::Matrix<double, 4, 1> g;
    g.head<2>() = -ge;
    g.tail<2>() = ge;
    Eigen::Matrix<double, 4, 4> h;
    h.topLeftCorner<2, 2>() = he;
    h.topRightCorner<2, 2>() = -he;
    h.bottomLeftCorner<2, 2>() = -he;
    h.bottomRightCorner<2, 2>() = he;
    assembler.add<2>({i, i + 1}, g, h);
  }

  // Bending at node j: (B/2) lbar (phi / lambda)^2 with phi the angle from the incoming direction
  // a to the outgoing direction b and lambda = (|a| + |b|) / 2 the deformed length the turn is
  // spread over (only moving edges count). a = e_{j-1} = x_j - x_{j-1} (the clamp tangent at
  // j = 0), b = e_j = x_{j+1} - x_j (the grasp tangent at j = N); the clamp tangents do not move.
  const Vector2 start_tangent(1.0, 0.0);
  Eigen::Matrix<double, 4, 6> to_nodes = Eigen::Matrix<double, 4, 6>::Zero();
  to_nodes.block<2, 2>(0, 0) = -identity;
  to_nodes.block<2, 2>(0, 2) = identity;
  to_nodes.block<2, 2>(2, 2) = -identity;
  to_nodes.block<2, 2>(2, 4) = identity;
  for (int j = 0; j <= segments_; ++j) {
    const bool a_moves = j > 0, b_moves = j < segments_;
    const Vector2 a = a_moves ? Vector2(nodes.col(j) - nodes.col(j - 1)) : start_tangent;
    const Vector2 b = b_moves ? Vector2(nodes.col(j + 1) - nodes.col(j)) : end_tangent_;
    const double phi = std::atan2(cross(a, b), a.dot(b));
    const double c = 0.5 * bending_stiffness_ * (a_moves && b_moves ? l : 0.5 * l);

    // Derivatives of phi and lambda with respect to the edge vectors (a, b), then of
    // U = c phi^2 lambda^-2, then mapped to nodes (j-1, j, j+1) through a = x_j - x_{j-1},
    // b = x_{j+1} - x_j.
    Eigen::Matrix<double, 4, 1> dphi = Eigen::Matrix<double, 4, 1>::Zero(), dlam = dphi;
    Eigen::Matrix<double, 4, 4> ddphi = Eigen::Matrix<double, 4, 4>::Zero(), ddlam = ddphi;
    double lambda = 0.0;
    if (a_moves) {
      const double r = a.norm();
      const Vector2 u = a / r;
      lambda += 0.5 * r;
      dphi.head<2>() = -angle_gradient(a);
      ddphi.topLeftCorner<2, 2>() = -angle_hessian(a);
      dlam.head<2>() = 0.5 * u;
      ddlam.topLeftCorner<2, 2>() = 0.5 / r * (identity - u * u.transpose());
    }
    if (b_moves) {
      const double r = b.norm();
      const Vector2 u = b / r;
      lambda += 0.5 * r;
      dphi.tail<2>() = angle_gradient(b);
      ddphi.bottomRightCorner<2, 2>() = angle_hessian(b);
      dlam.tail<2>() = 0.5 * u;
      ddlam.bottomRightCorner<2, 2>() = 0.5 / r * (identity - u * u.transpose());
    }
    const double il = 1.0 / lambda, il2 = il * il;
    energy += c * phi * phi * il2;
    const Eigen::Matrix<double, 4, 1> g_edges =
        c * (2 * phi * il2 * dphi - 2 * phi * phi * il2 * il * dlam);
    const Eigen::Matrix<double, 4, 4> mixed = dphi * dlam.transpose();
    const Eigen::Matrix<double, 4, 4> h_edges =
        c *
        (2 * il2 * (dphi * dphi.transpose() + phi * ddphi) -
         4 * phi * il2 * il * (mixed + mixed.transpose()) +
         6 * phi * phi * il2 * il2 * dlam * dlam.transpose() - 2 * phi * phi * il2 * il * ddlam);
    const Eigen::Matrix<double, 6, 1> g = to_nodes.transpose() * g_edges;
    const Eigen::Matrix<double, 6, 6> h = to_nodes.transpose() * h_edges * to_nodes;
    assembler.add<3>({j - 1, j, j + 1}, g, h);
  }

  if (hessian) assembler.finish(*hessian);
  return energy;
}

}  // namespace fprm
