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
  // One pass over the nodes on raw arrays for the energy, the gradient and its rate (for these
  // small sizes, loops the compiler vectorizes beat Eigen's products with their packing); the
  // Hessian, the bulk of the work (nodes x free points^2), is left to matrix products, which
  // Eigen blocks for registers.
  const int nodes = quadrature_nodes();
  const int m = free_points_;
  const int count = plate_.control_points;
  // Gradient entries are accumulated over all control points or the free ones only; `first`
  // is the first point whose derivative is kept.
  const int kept = all_points ? count : m;
  const int first = all_points ? 0 : 2;
  double* grad_x = nullptr;
  double* grad_z = nullptr;
  if (gradient) {
    gradient->setZero(2 * kept);
    grad_x = gradient->data();
    grad_z = grad_x + kept;
  }
  double* rate_x = nullptr;
  double* rate_z = nullptr;
  if (gradient_rate) {
    gradient_rate->setZero(2 * m);
    rate_x = gradient_rate->data();
    rate_z = rate_x + m;
  }
  // Rows 2j, 2j+1: the weighted node Hessian's blocks (x1 x1 | x3 x1 | x3 x3) times the free
  // points' basis rows at node j (a = d/du B, then b = d2/du2 B), so that each block of H is
  // (free basis)^T times a block of this.
  RowMatrix node_hessian(hessian ? 2 * nodes : 0, 3 * m);
  const double* x = p.data();  // column-major 2 x (n+1): x1 of P_i at x[2i], x3 at x[2i+1]
  const double* y = motion ? motion->data() : nullptr;
  const double inv_length = 1.0 / plate_.length;
  EnergyParts parts;
  for (int j = 0; j < nodes; ++j) {
    const double* a = weights_.data() + (2 * j) * count;  // d/du B_n^i(u_j)
    const double* b = a + count;                          // d2/du2 B_n^i(u_j)
    double tx = 0.0, tz = 0.0, dx = 0.0, dz = 0.0;
    for (int i = 0; i < count; ++i) {
      tx += a[i] * x[2 * i];
      tz += a[i] * x[2 * i + 1];
      dx += b[i] * x[2 * i];
      dz += b[i] * x[2 * i + 1];
    }
    const double w = node_weights_[j];
    const NodeDensity d =
        node_density(tx, dx, tz, dz, inv_length, bending_modulus_, stretching_modulus_,
                     gradient != nullptr, hessian != nullptr || gradient_rate != nullptr);
    parts.bending += w * bending_modulus_ * d.bending;
    parts.stretching += w * stretching_modulus_ * d.stretching;
    if (gradient) {
      const Vector4 g = w * d.gradient;
      const double* ak = a + first;
      const double* bk = b + first;
      for (int k = 0; k < kept; ++k) {
        grad_x[k] += g[0] * ak[k] + g[1] * bk[k];
        grad_z[k] += g[2] * ak[k] + g[3] * bk[k];
      }
    }
    if (gradient_rate) {
      // The node variables' rate along the motion, through the node Hessian, spread over the
      // free points like the gradient.
      Vector4 v = Vector4::Zero();  // (t_x, t'_x, t_z, t'_z) rates
      for (int i = 0; i < count; ++i) {
        v[0] += a[i] * y[2 * i];
        v[1] += b[i] * y[2 * i];
        v[2] += a[i] * y[2 * i + 1];
        v[3] += b[i] * y[2 * i + 1];
      }
      const Vector4 r = w * (d.hessian * v);
      const double* af = a + 2;
      const double* bf = b + 2;
      for (int k = 0; k < m; ++k) {
        rate_x[k] += r[0] * af[k] + r[1] * bf[k];
        rate_z[k] += r[2] * af[k] + r[3] * bf[k];
      }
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
  const auto free_basis = weights_.middleCols(2, m);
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
