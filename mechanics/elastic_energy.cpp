#include "mechanics/elastic_energy.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fprm {

namespace {

using Vector4 = Eigen::Vector4d;
using Matrix4 = Eigen::Matrix4d;

// Energy density per unit area at one node and, when asked, its gradient and Hessian with respect
// to the node variables v = (t_x, t'_x, t_z, t'_z) (this order keeps the x1 and x3 blocks apart).
struct NodeDensity {
  double bending = 0.0;     // chi^2 = c^2 / s^3 with c = t × t', s = |t|^2
  double stretching = 0.0;  // eps^2 with eps = |t|/L - 1
  Vector4 gradient;         // d(Kb chi^2 + Ks eps^2)/dv
  Matrix4 hessian;
};

NodeDensity node_density(double tx, double dx, double tz, double dz, double length, double kb,
                         double ks, bool want_gradient, bool want_hessian) {
  NodeDensity out;
  const double s = tx * tx + tz * tz;
  const double c = tx * dz - tz * dx;
  const double inv_s = 1.0 / s;
  const double inv_s3 = inv_s * inv_s * inv_s;
  const double r = std::sqrt(s);
  const double eps = r / length - 1.0;
  out.bending = c * c * inv_s3;
  out.stretching = eps * eps;
  if (!want_gradient && !want_hessian) return out;

  const Vector4 grad_c(dz, -tz, -dx, tx);
  const Vector4 grad_s(2.0 * tx, 0.0, 2.0 * tz, 0.0);
  // phi = c^2 s^-3: d phi = 2 c s^-3 dc - 3 c^2 s^-4 ds.
  const double phi_c = 2.0 * c * inv_s3;
  const double phi_s = -3.0 * c * c * inv_s3 * inv_s;
  // psi = (sqrt(s)/L - 1)^2: d psi / ds = eps / (L r), d2 psi / ds2 = 1 / (2 L r^3).
  const double psi_s = eps / (length * r);
  out.gradient = kb * (phi_c * grad_c + phi_s * grad_s) + ks * psi_s * grad_s;
  if (!want_hessian) return out;

  const double psi_ss = 0.5 / (length * r * s);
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

// Rows 2j, 2j+1 of out = block (2x2) times rows 2j, 2j+1 of g: one node's share of D·G.
template <typename Block, typename In, typename Out>
void apply_block(const Block& block, const In& g, int j, Out& out) {
  out.row(2 * j) = block(0, 0) * g.row(2 * j) + block(0, 1) * g.row(2 * j + 1);
  out.row(2 * j + 1) = block(1, 0) * g.row(2 * j) + block(1, 1) * g.row(2 * j + 1);
}

}  // namespace

double stretching_share(const EnergyParts& parts) {
  const double total = parts.total();
  return total > 0.0 ? parts.stretching / total : 0.0;
}

ElasticEnergy::ElasticEnergy(const Plate& plate, int simpson_intervals)
    : plate_(plate), intervals_(simpson_intervals), free_points_(plate.control_points - 4) {
  if (plate.control_points < 5)
    throw std::invalid_argument("ElasticEnergy: need at least 5 control points, got " +
                                std::to_string(plate.control_points));
  if (simpson_intervals < 2 || simpson_intervals % 2 != 0)
    throw std::invalid_argument("ElasticEnergy: Simpson intervals must be even and >= 2, got " +
                                std::to_string(simpson_intervals));
  const int n = plate.degree();
  const int nodes = intervals_ + 1;
  weights_.resize(2 * nodes, n + 1);
  node_weights_.resize(nodes);
  const double h = 1.0 / intervals_;
  const double scale = plate.width * plate.length;
  for (int j = 0; j < nodes; ++j) {
    const double u = static_cast<double>(j) / intervals_;
    weights_.row(2 * j) = bernstein_basis(n, u, 1).transpose();
    weights_.row(2 * j + 1) = bernstein_basis(n, u, 2).transpose();
    const double simpson = (j == 0 || j == intervals_) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0);
    node_weights_[j] = scale * simpson * h / 3.0;
  }
  const double nu = plate.material.poisson_ratio;
  const double e = plate.material.youngs_modulus / (1.0 - nu * nu);
  const double thickness = plate.thickness;
  bending_modulus_ = e * thickness * thickness * thickness / 24.0;
  stretching_modulus_ = e * thickness / 2.0;
}

EnergyParts ElasticEnergy::integrate(const ControlPoints& p, Eigen::VectorXd* gradient,
                                     bool all_points, Eigen::MatrixXd* hessian) const {
  if (p.cols() != plate_.control_points)
    throw std::invalid_argument("ElasticEnergy: expected " + std::to_string(plate_.control_points) +
                                " control points, got " + std::to_string(p.cols()));
  const int nodes = intervals_ + 1;
  const int m = free_points_;
  // Column 0 holds (t_x, t'_x) of node j in rows 2j, 2j+1; column 1 holds (t_z, t'_z).
  const Eigen::Matrix<double, Eigen::Dynamic, 2> t = weights_ * p.transpose();
  const auto free_weights = weights_.middleCols(2, m);

  Eigen::VectorXd node_grad_x, node_grad_z;
  if (gradient) {
    node_grad_x.resize(2 * nodes);
    node_grad_z.resize(2 * nodes);
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMajor dxx_g, dxz_g, dzz_g;  // block-diagonal node Hessians times the free weights
  if (hessian) {
    dxx_g.resize(2 * nodes, m);
    dxz_g.resize(2 * nodes, m);
    dzz_g.resize(2 * nodes, m);
  }

  EnergyParts parts;
  const double length = plate_.length;
  for (int j = 0; j < nodes; ++j) {
    const double w = node_weights_[j];
    const NodeDensity d = node_density(t(2 * j, 0), t(2 * j + 1, 0), t(2 * j, 1), t(2 * j + 1, 1),
                                       length, bending_modulus_, stretching_modulus_,
                                       gradient != nullptr, hessian != nullptr);
    parts.bending += w * bending_modulus_ * d.bending;
    parts.stretching += w * stretching_modulus_ * d.stretching;
    if (gradient) {
      node_grad_x.segment<2>(2 * j) = w * d.gradient.head<2>();
      node_grad_z.segment<2>(2 * j) = w * d.gradient.tail<2>();
    }
    if (hessian) {
      const Matrix4 h = w * d.hessian;
      apply_block(h.block<2, 2>(0, 0), free_weights, j, dxx_g);
      apply_block(h.block<2, 2>(0, 2), free_weights, j, dxz_g);
      apply_block(h.block<2, 2>(2, 2), free_weights, j, dzz_g);
    }
  }

  if (gradient) {
    const int points = all_points ? plate_.control_points : m;
    gradient->resize(2 * points);
    if (all_points) {
      gradient->head(points).noalias() = weights_.transpose() * node_grad_x;
      gradient->tail(points).noalias() = weights_.transpose() * node_grad_z;
    } else {
      gradient->head(m).noalias() = free_weights.transpose() * node_grad_x;
      gradient->tail(m).noalias() = free_weights.transpose() * node_grad_z;
    }
  }
  if (hessian) {
    hessian->resize(2 * m, 2 * m);
    hessian->topLeftCorner(m, m).noalias() = free_weights.transpose() * dxx_g;
    hessian->topRightCorner(m, m).noalias() = free_weights.transpose() * dxz_g;
    hessian->bottomLeftCorner(m, m) = hessian->topRightCorner(m, m).transpose();
    hessian->bottomRightCorner(m, m).noalias() = free_weights.transpose() * dzz_g;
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
