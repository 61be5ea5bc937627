#include "fprm/mechanics/elastica_shooting.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>

namespace fprm {

namespace {

// State: x, z, theta, kappa; then d(x, z, theta, kappa)/dp_j for j = 0, 1, 2; then the energy.
constexpr int kStateSize = 17;
using State = std::array<double, kStateSize>;

// A Jacobi determinant whose magnitude is below this fraction of the product of its column norms
// carries no reliable sign; such samples are skipped when counting sign changes.
constexpr double kDeterminantNoise = 1e-10;
// Near s = 0 the determinant is kappa(0)^2 s^9 / 8640 (> 0 whatever the loads: the leading
// Taylor terms of the three fields, which cancel to 1/12 of their size), but the fields' s^5
// terms are integrated by RK4 with an error ~1/m^4 of their size after m steps, whatever the
// step: the sign of the first steps is unreliable. It starts at +1 and is read from step
// kFirstSignStep on (relative error ~12/m^4, 3e-3 at m = 8).
constexpr int kFirstSignStep = 8;

State derivative(const State& y, const Eigen::Vector3d& p) {
  const double c = std::cos(y[2]), s = std::sin(y[2]);
  const double n1 = p[1], n3 = p[2];
  State f;
  f[0] = c;
  f[1] = s;
  f[2] = y[3];
  f[3] = n1 * s - n3 * c;
  const double stiffness = n1 * c + n3 * s;  // d kappa' / d theta
  for (int j = 0; j < 3; ++j) {
    const int o = 4 + 4 * j;
    f[o + 0] = -s * y[o + 2];
    f[o + 1] = c * y[o + 2];
    f[o + 2] = y[o + 3];
    f[o + 3] = stiffness * y[o + 2] + (j == 1 ? s : 0.0) - (j == 2 ? c : 0.0);
  }
  f[16] = 0.5 * y[3] * y[3];
  return f;
}

State axpy(const State& y, double a, const State& k) {
  State out;
  for (int i = 0; i < kStateSize; ++i) out[i] = y[i] + a * k[i];
  return out;
}

// (theta, x, z) rows of the Jacobi fields, columns p_j.
Eigen::Matrix3d jacobi_fields(const State& y) {
  Eigen::Matrix3d m;
  for (int j = 0; j < 3; ++j) m.col(j) << y[6 + 4 * j], y[4 + 4 * j], y[5 + 4 * j];
  return m;
}

// det / product of column norms; 0 when a column vanishes.
double relative_determinant(const Eigen::Matrix3d& m) {
  const double scale = m.col(0).norm() * m.col(1).norm() * m.col(2).norm();
  return scale > 0.0 ? m.determinant() / scale : 0.0;
}

}  // namespace

ShootingEnd shoot(const Eigen::Vector3d& p, int steps, ShootingTrace* trace) {
  State y{};
  y[3] = p[0];
  y[4 + 3] = 1.0;  // d kappa(0) / d kappa(0)
  const double h = 1.0 / steps;
  int last_sign = 1;
  if (trace) {
    trace->states.resize(4, steps + 1);
    trace->states.col(0) << 0.0, 0.0, 0.0, p[0];
    trace->conjugate_points = 0;
  }
  for (int k = 0; k < steps; ++k) {
    const State k1 = derivative(y, p);
    const State k2 = derivative(axpy(y, 0.5 * h, k1), p);
    const State k3 = derivative(axpy(y, 0.5 * h, k2), p);
    const State k4 = derivative(axpy(y, h, k3), p);
    for (int i = 0; i < kStateSize; ++i) y[i] += h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
    if (!trace) continue;
    trace->states.col(k + 1) << y[0], y[1], y[2], y[3];
    const double det = relative_determinant(jacobi_fields(y));
    if (k + 1 < kFirstSignStep || std::abs(det) <= kDeterminantNoise) continue;
    const int sign = det > 0.0 ? 1 : -1;
    if (sign != last_sign) ++trace->conjugate_points;
    last_sign = sign;
  }
  ShootingEnd out;
  out.end << y[0], y[1], y[2];
  for (int j = 0; j < 3; ++j) out.jacobian.col(j) << y[4 + 4 * j], y[5 + 4 * j], y[6 + 4 * j];
  if (trace) {
    trace->energy = y[16];
    trace->end_conditioning = std::abs(relative_determinant(jacobi_fields(y)));
  }
  return out;
}

}  // namespace fprm
