#include "fprm/mechanics/arc_length_resampling.hpp"

#include <algorithm>
#include <stdexcept>

namespace fprm {

namespace {

Eigen::VectorXd cumulative_length(const Eigen::Matrix2Xd& curve) {
  Eigen::VectorXd s(curve.cols());
  s[0] = 0.0;
  for (Eigen::Index k = 1; k < curve.cols(); ++k)
    s[k] = s[k - 1] + (curve.col(k) - curve.col(k - 1)).norm();
  return s;
}

Eigen::Vector2d point_at_length(const Eigen::Matrix2Xd& curve, const Eigen::VectorXd& s,
                                double length) {
  const Eigen::Index last = curve.cols() - 1;
  const auto it = std::upper_bound(s.data(), s.data() + s.size(), length);
  const Eigen::Index k = std::clamp<Eigen::Index>(it - s.data() - 1, 0, last - 1);
  const double piece = s[k + 1] - s[k];
  const double t = piece > 0.0 ? std::clamp((length - s[k]) / piece, 0.0, 1.0) : 0.0;
  return (1.0 - t) * curve.col(k) + t * curve.col(k + 1);
}

}  // namespace

Eigen::Matrix2Xd resample_by_arc_length(const Eigen::Matrix2Xd& curve, int segments) {
  if (curve.cols() < 2 || segments < 1)
    throw std::invalid_argument("resample_by_arc_length: need 2 points and 1 segment");
  const Eigen::VectorXd s = cumulative_length(curve);
  Eigen::Matrix2Xd out(2, segments + 1);
  for (int j = 0; j <= segments; ++j)
    out.col(j) = point_at_length(curve, s, s[s.size() - 1] * j / segments);
  out.col(0) = curve.col(0);
  out.col(segments) = curve.col(curve.cols() - 1);
  return out;
}

}  // namespace fprm
