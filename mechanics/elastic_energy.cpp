#include "fprm/mechanics/elastic_energy.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fprm {

namespace {

using Vector4 = Eigen::Vector4d;
using Matrix4 = Eigen::Matrix4d;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Energy density per unit area at one node and, when asked, its gradient and Hessian with respect
// to the node variables v = (t_x, t'_x, t_z, t'_z) (this order keeps the x1 and x3 blocks apart).
struct NodeDensity {
  double bending = 0.0;     // chi^2 = c^2 / s^3 with c = t × t', s = |t|^2
  double stretching = 0.0;  // eps^2 with eps = |t|/L - 1
  Vector4 gradient;         // d(Kb chi^2 + Ks eps^2)/dv
  Matrix4 hessian;
};

// One square root and one division per node: they dominate the cost of a node otherwise.
NodeDensity node_density(double tx, double dx, double tz, double dz, double inv_length, double kb,
                         double ks, bool want_gradient, bool want_hessian) {
  NodeDensity out;
  const double s = tx * tx + tz * tz;
  const double c = tx * dz - tz * dx;
  const double r = std::sqrt(s);
  const double inv_r = 1.0 / r;
  const double inv_s = inv_r * inv_r;
  const double inv_s3 = inv_s * inv_s * inv_s;
  const double eps = r * inv_length - 1.0;
  out.bending = c * c * inv_s3;
  out.stretching = eps * eps;
  if (!want_gradient && !want_hessian) return out;

  const Vector4 grad_c(dz, -tz, -dx, tx);
  const Vector4 grad_s(2.0 * tx, 0.0, 2.0 * tz, 0.0);
  // phi = c^2 s^-3: d phi = 2 c s^-3 dc - 3 c^2 s^-4 ds.
  const double phi_c = 2.0 * c * inv_s3;
  const double phi_s = -3.0 * c * c * inv_s3 * inv_s;
  // psi = (sqrt(s)/L - 1)^2: d psi / ds = eps / (L r), d2 psi / ds2 = 1 / (2 L r^3).
  const double psi_s = eps * inv_length * inv_r;
  out.gradient = kb * (phi_c * grad_c + phi_s * grad_s) + ks * psi_s * grad_s;
  if (!want_hessian) return out;

  const double psi_ss = 0.5 * inv_length * inv_r * inv_s;
  const double phi_cc = 2.0 * inv_s3;
  const double phi_cs = -6.0 * c * inv_s3 * inv_s;
  const double phi_ss = 12.0 * c * c * inv_s3 * inv_s * inv_s;
  const Matrix4 cross = grad_c * grad_s.transpose();
  Matrix4 h = kb * (phi_cc * grad_c * grad_c.transpose() + phi_cs * (cross + cross.transpose()) +
                    phi_ss * grad_s * grad_s.transpose()) +
              (ks * psi_ss) * grad_s * grad_s.transpose();
  // Second derivatives of c (d2c/dt_x dt'_z = 1, d2c/dt'_x dt_z = -1) and of s (2 on t_x, t_z).
  const double c_term = kb * phi_c;
  h(0, 3) += c_term;
  h(3, 0) += c_term;
  h(1, 2) -= c_term;
  h(2, 1) -= c_term;
  const double s_term = 2.0 * (kb * phi_s + ks * psi_s);
  h(0, 0) += s_term;
  h(2, 2) += s_term;
  out.hessian = h;
  return out;
}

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
  weights_.resize(2 * nodes, n + 1);
  node_weights_.resize(nodes);
  const double scale = plate.width * plate.length;
  for (int j = 0; j < nodes; ++j) {
    const double u = rule.nodes[j];
    weights_.row(2 * j) = bernstein_basis(n, u, 1).transpose();
    weights_.row(2 * j + 1) = bernstein_basis(n, u, 2).transpose();
    node_weights_[j] = scale * rule.weights[j];
  }
  const double nu = plate.material.poisson_ratio;
  const double e = plate.material.youngs_modulus / (1.0 - nu * nu);
  const double thickness = plate.thickness;
  bending_modulus_ = e * thickness * thickness * thickness / 24.0;
  stretching_modulus_ = e * thickness / 2.0;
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
  // Three phases, so that the work proportional to nodes x control points (x control points)
  // is matrix products, which Eigen blocks for registers: the node variables of every node at
  // once, then the node densities and their derivatives node by node, then their spread over
  // the control points. Row 2j of the node arrays belongs to t (basis a = d/du B) at node j,
  // row 2j+1 to t' (basis b = d2/du2 B); column 0 to x1, column 1 to x3.
  const int nodes = quadrature_nodes();
  const int m = free_points_;
  const int count = plate_.control_points;
  const bool want_gradient = gradient != nullptr;
  const bool want_second = hessian != nullptr || gradient_rate != nullptr;
  // (t_x, t_z) in row 2j and (t'_x, t'_z) in row 2j+1.
  const Eigen::MatrixX2d variables = weights_ * p.transpose();
  Eigen::MatrixX2d rates;  // the same for `motion`
  if (gradient_rate) rates.noalias() = weights_ * motion->transpose();
  // Node-variable derivatives of the weighted density, laid out like `variables`.
  Eigen::MatrixX2d node_gradient(want_gradient ? 2 * nodes : 0, 2);
  Eigen::MatrixX2d node_rate(gradient_rate ? 2 * nodes : 0, 2);
  // Rows 2j, 2j+1: the node Hessian's blocks (x1 x1 | x3 x1 | x3 x3) times the free points'
  // basis rows, so that H = (free basis)^T times this, block by block.
  RowMatrix node_hessian(hessian ? 2 * nodes : 0, 3 * m);
  const double inv_length = 1.0 / plate_.length;
  EnergyParts parts;
  for (int j = 0; j < nodes; ++j) {
    const double tx = variables(2 * j, 0), tz = variables(2 * j, 1);
    const double dx = variables(2 * j + 1, 0), dz = variables(2 * j + 1, 1);
    const double w = node_weights_[j];
    const NodeDensity d = node_density(tx, dx, tz, dz, inv_length, bending_modulus_,
                                       stretching_modulus_, want_gradient, want_second);
    parts.bending += w * bending_modulus_ * d.bending;
    parts.stretching += w * stretching_modulus_ * d.stretching;
    if (want_gradient) {
      node_gradient.row(2 * j) << w * d.gradient[0], w * d.gradient[2];
      node_gradient.row(2 * j + 1) << w * d.gradient[1], w * d.gradient[3];
    }
    if (gradient_rate) {
      const Vector4 v(rates(2 * j, 0), rates(2 * j + 1, 0), rates(2 * j, 1), rates(2 * j + 1, 1));
      const Vector4 r = w * (d.hessian * v);
      node_rate.row(2 * j) << r[0], r[2];
      node_rate.row(2 * j + 1) << r[1], r[3];
    }
    if (hessian) {
      const Matrix4 hn = w * d.hessian;
      const auto basis = weights_.block(2 * j, 2, 2, m);
      auto rows = node_hessian.middleRows(2 * j, 2);
      rows.leftCols(m).noalias() = hn.topLeftCorner<2, 2>() * basis;
      rows.middleCols(m, m).noalias() = hn.bottomLeftCorner<2, 2>() * basis;
      rows.rightCols(m).noalias() = hn.bottomRightCorner<2, 2>() * basis;
    }
  }
  if (gradient) {
    // Over all control points or the free ones only, as the x1 block then the x3 block: the
    // column-major layout of a (kept x 2) matrix.
    const int kept = all_points ? count : m;
    gradient->resize(2 * kept);
    Eigen::Map<Eigen::MatrixX2d>(gradient->data(), kept, 2).noalias() =
        weights_.middleCols(all_points ? 0 : 2, kept).transpose() * node_gradient;
  }
  const auto free_basis = weights_.middleCols(2, m);
  if (gradient_rate) {
    gradient_rate->resize(2 * m);
    Eigen::Map<Eigen::MatrixX2d>(gradient_rate->data(), m, 2).noalias() =
        free_basis.transpose() * node_rate;
  }
  if (hessian) {
    // H_x3x1 in full, of H_x1x1 and H_x3x3 only the lower triangles (mirrored after, so that H
    // is exactly symmetric); H_x1x3 is H_x3x1 transposed.
    Eigen::MatrixXd& h = *hessian;
    h.resize(2 * m, 2 * m);
    const auto basis_t = free_basis.transpose();
    h.bottomLeftCorner(m, m).noalias() = basis_t * node_hessian.middleCols(m, m);
    h.topRightCorner(m, m) = h.bottomLeftCorner(m, m).transpose();
    for (const int first : {0, m}) {
      auto block = h.block(first, first, m, m);
      block.triangularView<Eigen::Lower>() =
          basis_t * node_hessian.middleCols(first == 0 ? 0 : 2 * m, m);
      block.triangularView<Eigen::StrictlyUpper>() = block.transpose();
    }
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
