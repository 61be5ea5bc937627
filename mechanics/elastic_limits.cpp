#include "fprm/mechanics/elastic_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "fprm/mechanics/elastica_midline.hpp"

namespace fprm {

namespace {

// Control points of the derivative curve: k (P_{i+1} - P_i).
Eigen::Matrix2Xd hodograph(const Eigen::Matrix2Xd& points) {
  const Eigen::Index k = points.cols() - 1;
  return static_cast<double>(k) * (points.rightCols(k) - points.leftCols(k));
}

std::string format(const char* pattern, double a, double b) {
  char buffer[160];
  std::snprintf(buffer, sizeof buffer, pattern, a, b);
  return buffer;
}

// Fills the verdict of `check` from its measured values: self-contact, reachability, strain and
// curvature against the limits, each failure in words.
void judge(const Plate& plate, const Grasp& grasp, ElasticCheck& check) {
  check.self_contact = !(check.self_distance >= plate.thickness);

  std::vector<std::string> reasons;
  if (check.self_contact)
    reasons.push_back(
        format("self-contact: two parts of the plate come %.3g m close, less than "
               "its thickness %.3g m",
               check.self_distance, plate.thickness));
  if (!check.reachable)
    reasons.push_back(
        format("the grasped edges are %.4g m apart, more than the plate length %.4g m",
               std::hypot(grasp.x1, grasp.x3), plate.length));
  if (!(check.max_strain <= check.strain_limit))
    reasons.push_back(
        format("strain %.3g exceeds the yield strain %.3g", check.max_strain, check.strain_limit));
  if (!(check.max_curvature <= check.curvature_limit))
    reasons.push_back(format("curvature %.3g 1/m exceeds the limit %.3g 1/m", check.max_curvature,
                             check.curvature_limit));
  check.admissible = reasons.empty();
  for (const std::string& reason : reasons)
    check.reason += (check.reason.empty() ? "" : "; ") + reason;
}

}  // namespace

SelfDistanceOptions self_contact_options(const Plate& plate, double cap) {
  SelfDistanceOptions options;
  options.neighbourhood = std::numbers::pi / (2.0 * plate.curvature_limit());
  options.tolerance = 0.1 * plate.thickness;
  options.cap = cap > 0.0 ? cap : std::max(plate.thickness, plate.length / 20.0);
  return options;
}

ElasticCheck check_elastic_limits(const Plate& plate, const Grasp& grasp,
                                  const ControlPoints& points, int samples) {
  if (samples < 2) throw std::invalid_argument("check_elastic_limits: need at least 2 samples");
  if (points.cols() < 3) throw std::invalid_argument("check_elastic_limits: need >= 3 points");
  ElasticCheck check;
  check.strain_limit = plate.material.yield_strain;
  check.curvature_limit = plate.curvature_limit();
  check.reachable = grasp_reachable(plate, grasp);

  const Eigen::Matrix2Xd tangent = hodograph(points);
  const Eigen::Matrix2Xd tangents = sample_bezier(tangent, samples);
  const Eigen::Matrix2Xd seconds = sample_bezier(hodograph(tangent), samples);
  const double length = plate.length;
  for (int j = 0; j < samples; ++j) {
    const Eigen::Vector2d t = tangents.col(j);
    const Eigen::Vector2d d = seconds.col(j);
    const double speed = t.norm();
    check.max_strain = std::max(check.max_strain, std::abs(speed - length) / length);
    const double cross = t.x() * d.y() - t.y() * d.x();
    check.max_curvature = std::max(check.max_curvature, std::abs(cross) / (speed * speed * speed));
  }

  check.self_distance = self_distance(BezierCurve(points), self_contact_options(plate));
  judge(plate, grasp, check);
  return check;
}

double locking_threshold(const Plate& plate) {
  const double slenderness = plate.thickness / plate.length;
  return std::max(kLockingStretchingShare, kLockingThicknessFactor * slenderness * slenderness);
}

bool locking_suspected(const Plate& plate, const Equilibrium& equilibrium) {
  return grasp_reachable(plate, equilibrium.grasp) &&
         stretching_share(equilibrium.energy) > locking_threshold(plate);
}

ElasticCheck check_elastica_limits(const Plate& plate, const ElasticaSolution& solution) {
  ElasticCheck check;
  check.strain_limit = plate.material.yield_strain;
  check.curvature_limit = plate.curvature_limit();
  check.reachable = grasp_reachable(plate, solution.grasp);
  // Inextensible: no membrane strain. Between two nodes theta' changes by at most |n| / B times
  // their distance, so the nodes' largest |theta'| plus half of that bounds the whole curve.
  const double spacing = plate.length / (solution.nodes.cols() - 1);
  check.max_curvature =
      solution.max_curvature + 0.5 * spacing * solution.force.norm() / plate.bending_stiffness();
  check.self_distance = polyline_self_distance(
      solution.nodes, elastica_chord_error(plate, solution, 1), self_contact_options(plate));
  judge(plate, solution.grasp, check);
  return check;
}

}  // namespace fprm
