#include "fprm/mechanics/grasp.hpp"

#include <cmath>
#include <stdexcept>

namespace fprm {

namespace {

bool within(double value, double lo, double hi) { return value >= lo && value <= hi; }

}  // namespace

bool GraspBounds::contains(const Grasp& grasp) const {
  return within(grasp.x1, min.x1, max.x1) && within(grasp.x3, min.x3, max.x3) &&
         within(grasp.theta, min.theta, max.theta);
}

void apply_grasp(const Plate& plate, const Grasp& grasp, ControlPoints& points) {
  const int n = static_cast<int>(points.cols()) - 1;
  if (n < 3) throw std::invalid_argument("apply_grasp: need at least 4 control points");
  const double step = plate.length / n;
  points.col(0) << 0.0, 0.0;
  points.col(1) << step, 0.0;
  points.col(n - 1) << grasp.x1 - step * std::cos(grasp.theta),
      grasp.x3 - step * std::sin(grasp.theta);
  points.col(n) << grasp.x1, grasp.x3;
}

bool grasp_reachable(const Plate& plate, const Grasp& grasp) {
  return std::hypot(grasp.x1, grasp.x3) <= plate.length;
}

}  // namespace fprm
