#include "fprm/planning/random_streams.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "fprm/planning/configuration.hpp"

namespace fprm {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::mt19937_64 random_stream(std::uint64_t seed, std::uint64_t purpose, std::uint64_t index) {
  return std::mt19937_64(splitmix64(splitmix64(splitmix64(seed) ^ purpose) ^ index));
}

double uniform(std::mt19937_64& engine, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(engine);
}

Grasp uniform_grasp(std::mt19937_64& engine, const GraspBounds& bounds) {
  // Braced initialisation evaluates its elements in order, so the draws are x1, x3, theta.
  return Grasp{uniform(engine, bounds.min.x1, bounds.max.x1),
               uniform(engine, bounds.min.x3, bounds.max.x3),
               uniform(engine, bounds.min.theta, bounds.max.theta)};
}

Eigen::Vector3d uniform_rotation_vector(std::mt19937_64& engine) {
  const double u1 = uniform(engine, 0.0, 1.0);
  const double u2 = uniform(engine, 0.0, 2.0 * std::numbers::pi);
  const double u3 = uniform(engine, 0.0, 2.0 * std::numbers::pi);
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
  const Eigen::Quaterniond q(a * std::cos(u2), a * std::sin(u2), b * std::sin(u3),
                             b * std::cos(u3));
  return rotation_vector(q.normalized().toRotationMatrix());
}

Eigen::VectorXd uniform_direction(std::mt19937_64& engine, int dimension) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Eigen::VectorXd d(dimension);
  do {
    for (int i = 0; i < dimension; ++i) d[i] = normal(engine);
  } while (d.norm() < 1e-12);
  return d.normalized();
}

}  // namespace fprm
