#include "fprm/mechanics/elastic_energy.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "fprm/mechanics/moment_hessian.hpp"

namespace fprm {

namespace {

// Columns of the per-call scratch (one row per node). The node variables v = (t_x, t'_x, t_z,
// t'_z) come in pairs (t_x, t'_x) and (t_z, t'_z) so that each pair is one contiguous column of
// 2N values, the product of the stacked basis with a coordinate row of the control points; the
// weighted gradient and rate likewise, for the transposed products. From kH0: the node Hessian's
// entries (kNodeHessianEntries); from kR0: the weighted node Hessian times a motion's node
// variables (from kV0); then per-node intermediates; from kWeighted: the entries times the
// node weights.
// clang-format off
enum Column : int {
  kTx, kDx, kTz, kDz,
  kG0, kG1, kG2, kG3,
  kH0,
  kR0 = kH0 + kNodeHessianColumns, kR1, kR2, kR3,
  kV0, kV1, kV2, kV3,
  kS, kC, kInvR, kInvS3, kEps, kPhiC, kPhiS, kPsiS, kAlpha, kBeta, kGamma,
  kWeighted,
  kColumns = kWeighted + kNodeHessianColumns
};
// clang-format on

}  // namespace

double stretching_share(const EnergyParts& parts) {
  const double total = parts.total();
  return total > 0.0 ? parts.stretching / total : 0.0;
}

ElasticEnergy::ElasticEnergy(const Plate& plate, int simpson_intervals)
    : ElasticEnergy(plate, simpson_rule(simpson_intervals)) {
  intervals_ = simpson_intervals;
}

ElasticEnergy::ElasticEnergy(const Plate& plate, const QuadratureRule& rule)
    : plate_(plate), intervals_(0), free_points_(plate.control_points - 4) {
  if (plate.control_points < 5)
    throw std::invalid_argument("ElasticEnergy: need at least 5 control points, got " +
                                std::to_string(plate.control_points));
  if (rule.nodes.empty() || rule.nodes.size() != rule.weights.size())
    throw std::invalid_argument("ElasticEnergy: empty quadrature rule or nodes without weights");
  const int n = plate.degree();
  const int nodes = static_cast<int>(rule.nodes.size());
  basis_.resize(2 * nodes, n + 1);
  node_weights_.resize(nodes);
  const double scale = plate.width * plate.length;
  for (int j = 0; j < nodes; ++j) {
    const double u = rule.nodes[j];
    basis_.row(j) = bernstein_basis(n, u, 1).transpose();
    basis_.row(nodes + j) = bernstein_basis(n, u, 2).transpose();
    node_weights_[j] = scale * rule.weights[j];
  }
  const double nu = plate.material.poisson_ratio;
  const double e = plate.material.youngs_modulus / (1.0 - nu * nu);
  const double thickness = plate.thickness;
  bending_modulus_ = e * thickness * thickness * thickness / 24.0;
  stretching_modulus_ = e * thickness / 2.0;
  // The per-node products take per node 2 m^2 multiply-adds for the x3 x1 block, m (m + 1) for
  // the two triangles and 12 m for the weighted blocks times the basis rows.
  const double m = free_points_;
  const double per_node_operations = nodes * (2.0 * m * m + m * (m + 1.0) + 12.0 * m);
  auto moments = std::make_shared<const MomentHessian>(n, rule.nodes, node_weights_);
  if (moments->operations() < per_node_operations) moment_hessian_ = std::move(moments);
}

EnergyParts ElasticEnergy::integrate(const ControlPoints& p, Eigen::VectorXd* gradient,
                                     bool all_points, Eigen::MatrixXd* hessian,
                                     const ControlPoints* motion,
                                     Eigen::VectorXd* gradient_rate) const {
  for (const ControlPoints* points : {&p, motion})
    if (points && points->cols() != plate_.control_points)
      throw std::invalid_argument("ElasticEnergy: expected " +
                                  std::to_string(plate_.control_points) + " control points, got " +
                                  std::to_string(points->cols()));
  // Every step is an operation on whole columns of node values (products with the stacked basis,
  // or element-wise), which the compiler and Eigen vectorize across the nodes.
  const Eigen::Index nodes = quadrature_nodes();
  const int m = free_points_;
  const bool want_hessian = hessian || gradient_rate;
  Eigen::MatrixXd scratch(nodes, kColumns);
  const auto pair = [&](int first) {  // columns first, first + 1 as one vector of 2N
    return Eigen::Map<Eigen::VectorXd>(scratch.col(first).data(), 2 * nodes);
  };
  const auto col = [&](int c) { return scratch.col(c).array(); };
  pair(kTx).noalias() = basis_ * p.row(0).transpose();
  pair(kTz).noalias() = basis_ * p.row(1).transpose();
  const auto tx = col(kTx), dx = col(kDx), tz = col(kTz), dz = col(kDz);
  const auto w = node_weights_.array();
  const double inv_length = 1.0 / plate_.length;
  const double kb = bending_modulus_, ks = stretching_modulus_;

  // chi^2 = c^2 / s^3 with c = t × t', s = |t|^2; eps = |t|/L - 1. One square root and one
  // division per node.
  col(kS) = tx * tx + tz * tz;
  col(kC) = tx * dz - tz * dx;
  col(kInvR) = col(kS).sqrt().inverse();
  col(kInvS3) = col(kInvR).square().cube();
  col(kEps) = col(kS) * col(kInvR) * inv_length - 1.0;
  const auto c = col(kC), inv_r = col(kInvR), inv_s3 = col(kInvS3), eps = col(kEps);
  EnergyParts parts;
  parts.bending = kb * (w * c.square() * inv_s3).sum();
  parts.stretching = ks * (w * eps.square()).sum();
  if (!gradient && !want_hessian) return parts;

  // phi = c^2 s^-3: d phi = 2 c s^-3 dc - 3 c^2 s^-4 ds; psi = (sqrt(s)/L - 1)^2:
  // d psi / ds = eps / (L r). grad c = (t'_z, -t_z, -t'_x, t_x), grad s = (2 t_x, 0, 2 t_z, 0).
  col(kPhiC) = 2.0 * c * inv_s3;
  col(kPhiS) = -3.0 * c.square() * inv_s3 * inv_r.square();
  col(kPsiS) = eps * inv_length * inv_r;
  const auto phi_c = col(kPhiC), phi_s = col(kPhiS), psi_s = col(kPsiS);
  if (gradient) {
    col(kG0) = w * (kb * (phi_c * dz + 2.0 * phi_s * tx) + 2.0 * ks * psi_s * tx);
    col(kG1) = w * (-kb * phi_c * tz);
    col(kG2) = w * (kb * (-phi_c * dx + 2.0 * phi_s * tz) + 2.0 * ks * psi_s * tz);
    col(kG3) = w * (kb * phi_c * tx);
    const int kept = all_points ? plate_.control_points : m;
    const auto rows = basis_.middleCols(all_points ? 0 : 2, kept).transpose();
    gradient->resize(2 * kept);
    gradient->head(kept).noalias() = rows * pair(kG0);
    gradient->tail(kept).noalias() = rows * pair(kG2);
  }
  if (!want_hessian) return parts;

  // The node Hessian: alpha grad c grad c^T + beta (grad c grad s^T + grad s grad c^T) + gamma
  // grad s grad s^T, plus the second derivatives of c (d2c/dt_x dt'_z = 1, d2c/dt'_x dt_z = -1)
  // and of s (2 on t_x and t_z), each times its coefficient.
  const auto inv_s = inv_r.square();
  col(kAlpha) = 2.0 * kb * inv_s3;
  col(kBeta) = -6.0 * kb * c * inv_s3 * inv_s;
  col(kGamma) =
      12.0 * kb * c.square() * inv_s3 * inv_s.square() + 0.5 * ks * inv_length * inv_r * inv_s;
  const auto alpha = col(kAlpha), beta = col(kBeta), gamma = col(kGamma);
  const auto s_term = 2.0 * (kb * phi_s + ks * psi_s);
  const auto c_term = kb * phi_c;
  // The ten entries, in kNodeHessianEntries order.
  col(kH0 + 0) = alpha * dz * dz + 4.0 * beta * dz * tx + 4.0 * gamma * tx * tx + s_term;      // 00
  col(kH0 + 1) = alpha * dx * dx - 4.0 * beta * dx * tz + 4.0 * gamma * tz * tz + s_term;      // 22
  col(kH0 + 2) = -alpha * dx * dz + 2.0 * beta * (tz * dz - dx * tx) + 4.0 * gamma * tz * tx;  // 20
  col(kH0 + 3) = -alpha * dz * tz - 2.0 * beta * tx * tz;                                      // 01
  col(kH0 + 4) = -alpha * dx * tx + 2.0 * beta * tz * tx;                                      // 23
  col(kH0 + 5) = alpha * dx * tz - 2.0 * beta * tz * tz - c_term;                              // 21
  col(kH0 + 6) = alpha * tx * dz + 2.0 * beta * tx * tx + c_term;                              // 30
  col(kH0 + 7) = alpha * tz * tz;                                                              // 11
  col(kH0 + 8) = alpha * tx * tx;                                                              // 33
  col(kH0 + 9) = -alpha * tx * tz;                                                             // 31
  const auto entry = [&](int k) { return col(kH0 + k); };

  if (gradient_rate) {
    // The node variables' rate along the motion, through the node Hessian, spread over the free
    // points like the gradient.
    pair(kV0).noalias() = basis_ * motion->row(0).transpose();
    pair(kV2).noalias() = basis_ * motion->row(1).transpose();
    const auto v0 = col(kV0), v1 = col(kV1), v2 = col(kV2), v3 = col(kV3);
    col(kR0) = w * (entry(0) * v0 + entry(3) * v1 + entry(2) * v2 + entry(6) * v3);
    col(kR1) = w * (entry(3) * v0 + entry(7) * v1 + entry(5) * v2 + entry(9) * v3);
    col(kR2) = w * (entry(2) * v0 + entry(5) * v1 + entry(1) * v2 + entry(4) * v3);
    col(kR3) = w * (entry(6) * v0 + entry(9) * v1 + entry(4) * v2 + entry(8) * v3);
    const auto rows = basis_.middleCols(2, m).transpose();
    gradient_rate->resize(2 * m);
    gradient_rate->head(m).noalias() = rows * pair(kR0);
    gradient_rate->tail(m).noalias() = rows * pair(kR2);
  }
  if (!hessian) return parts;

  if (moment_hessian_) {
    moment_hessian_->assemble(scratch.middleCols(kH0, kNodeHessianColumns), *hessian);
    return parts;
  }
  // Per-node products: the weighted node Hessian's blocks (x1 x1 | x3 x1 | x3 x3) times the
  // free basis, rows 0..N-1 for the first-derivative variable of each block's column, N..2N-1
  // for the second; then each block of H is (free basis)^T times a block of this. H_x3x1 in
  // full, of H_x1x1 and H_x3x3 only the lower triangles (mirrored after, so that H is exactly
  // symmetric); H_x1x3 is H_x3x1 transposed.
  const auto first = basis_.block(0, 2, nodes, m);
  const auto second = basis_.block(nodes, 2, nodes, m);
  for (int k = 0; k < kNodeHessianColumns; ++k) col(kWeighted + k) = w * entry(k);
  const auto weighted = [&](int k) { return scratch.col(kWeighted + k).asDiagonal(); };
  Eigen::MatrixXd node_hessian(2 * nodes, 3 * m);
  // Block columns: (x1 x1: rows t_x, t'_x) (x3 x1: rows t_z, t'_z against t_x, t'_x) (x3 x3).
  constexpr int kBlocks[3][4] = {{0, 3, 3, 7}, {2, 5, 6, 9}, {1, 4, 4, 8}};
  for (int block = 0; block < 3; ++block) {
    const int* e = kBlocks[block];  // (row t, col t), (row t, col t'), (row t', col t), (t', t')
    node_hessian.block(0, block * m, nodes, m).noalias() =
        weighted(e[0]) * first + weighted(e[1]) * second;
    node_hessian.block(nodes, block * m, nodes, m).noalias() =
        weighted(e[2]) * first + weighted(e[3]) * second;
  }
  const auto basis_t = basis_.middleCols(2, m).transpose();
  Eigen::MatrixXd& h = *hessian;
  h.resize(2 * m, 2 * m);
  h.bottomLeftCorner(m, m).noalias() = basis_t * node_hessian.middleCols(m, m);
  h.topRightCorner(m, m) = h.bottomLeftCorner(m, m).transpose();
  for (const int block : {0, 2}) {
    auto target = h.block(block == 0 ? 0 : m, block == 0 ? 0 : m, m, m);
    target.triangularView<Eigen::Lower>() = basis_t * node_hessian.middleCols(block * m, m);
    target.triangularView<Eigen::StrictlyUpper>() = target.transpose();
  }
  return parts;
}

EnergyParts ElasticEnergy::parts(const ControlPoints& p) const {
  return integrate(p, nullptr, false, nullptr);
}

double ElasticEnergy::evaluate(const ControlPoints& p, Eigen::VectorXd* gradient,
                               Eigen::MatrixXd* hessian) const {
  return integrate(p, gradient, false, hessian).total();
}

Eigen::VectorXd ElasticEnergy::gradient_rate(const ControlPoints& p,
                                             const ControlPoints& motion) const {
  Eigen::VectorXd rate;
  integrate(p, nullptr, false, nullptr, &motion, &rate);
  return rate;
}

Eigen::Matrix2Xd ElasticEnergy::gradient_all(const ControlPoints& p) const {
  Eigen::VectorXd stacked;
  integrate(p, &stacked, true, nullptr);
  const int points = plate_.control_points;
  Eigen::Matrix2Xd out(2, points);
  out.row(0) = stacked.head(points).transpose();
  out.row(1) = stacked.tail(points).transpose();
  return out;
}

Eigen::VectorXd ElasticEnergy::free_coordinates_of(const ControlPoints& p) const {
  const int m = free_points_;
  Eigen::VectorXd q(2 * m);
  q.head(m) = p.row(0).segment(2, m).transpose();
  q.tail(m) = p.row(1).segment(2, m).transpose();
  return q;
}

void ElasticEnergy::set_free_coordinates(const Eigen::VectorXd& q, ControlPoints& p) const {
  const int m = free_points_;
  p.row(0).segment(2, m) = q.head(m).transpose();
  p.row(1).segment(2, m) = q.tail(m).transpose();
}

}  // namespace fprm
