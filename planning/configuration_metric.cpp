#include "fprm/planning/configuration_metric.hpp"

#include <cmath>
#include <stdexcept>

namespace fprm {

ConfigurationMetric::ConfigurationMetric(double plate_length) : length_(plate_length) {
  if (!(plate_length > 0.0)) throw std::invalid_argument("ConfigurationMetric: length must be > 0");
}

double ConfigurationMetric::distance(const Configuration& a, const Configuration& b) const {
  const double translation = (a.pose.translation - b.pose.translation).squaredNorm();
  const double rotation = length_ * rotation_distance(a.pose.rotation, b.pose.rotation);
  const double dx1 = a.grasp.x1 - b.grasp.x1;
  const double dx3 = a.grasp.x3 - b.grasp.x3;
  const double dtheta = length_ * (a.grasp.theta - b.grasp.theta);
  return std::sqrt(translation + rotation * rotation + dx1 * dx1 + dx3 * dx3 + dtheta * dtheta);
}

ConfigurationMetric::Embedding ConfigurationMetric::embed(
    const Configuration& configuration) const {
  Embedding out;
  out.head<3>() = configuration.pose.translation;
  const Eigen::Matrix3d rotation = rotation_matrix(configuration.pose.rotation);
  out.segment<9>(3) =
      Eigen::Map<const Eigen::Matrix<double, 9, 1>>(rotation.data()) * (length_ / std::sqrt(2.0));
  out.tail<3>() << configuration.grasp.x1, configuration.grasp.x3,
      length_ * configuration.grasp.theta;
  return out;
}

}  // namespace fprm
