#include "fprm/planning/motion_certificate.hpp"

#include <algorithm>
#include <cmath>

#include "fprm/geometry/midline_self_contact.hpp"
#include "fprm/planning/configuration_motion.hpp"

namespace fprm {

namespace {

struct Bisection {
  const Plate& plate;
  const ConfigurationValidator& validator;
  const CertificateOptions& options;
  MotionCertificate result;

  // Certifies [s0, s1] of the whole motion, whose ends are a and b. Returns false at the first
  // failure (result then says why and where).
  bool certify(const Configuration& a, double margin_a, double s0, const Configuration& b,
               double margin_b, double s1, int depth) {
    const double speed = motion_speed_bound(plate, a, b);
    const double bound = 0.5 * (margin_a + margin_b - speed);
    if (bound >= 0.0) {
      if (bound < result.least_margin) {
        result.least_margin = bound;
        // Where the two cones m_a - s delta and m_b - (1 - s) delta meet.
        const double t =
            speed > 0.0 ? std::clamp(0.5 + 0.5 * (margin_a - margin_b) / speed, 0.0, 1.0) : 0.5;
        result.where = s0 + t * (s1 - s0);
      }
      return true;
    }
    if (options.stop && options.stop->out_of_time()) {
      result.stopped = true;
      return false;
    }
    if (depth >= options.max_depth) {
      result.least_margin = bound;
      result.where = 0.5 * (s0 + s1);
      return false;
    }
    const Configuration middle = interpolate(a, b, 0.5);
    const double margin_middle = validator.margin(middle, options.cap);
    ++result.evaluations;
    const double s_middle = 0.5 * (s0 + s1);
    if (margin_middle < 0.0) {
      result.least_margin = margin_middle;
      result.where = s_middle;
      result.invalid_sample = true;
      return false;
    }
    return certify(a, margin_a, s0, middle, margin_middle, s_middle, depth + 1) &&
           certify(middle, margin_middle, s_middle, b, margin_b, s1, depth + 1);
  }
};

}  // namespace

MotionCertificate certify_motion(const Plate& plate, const ConfigurationValidator& validator,
                                 const Configuration& a, double margin_a, const Configuration& b,
                                 double margin_b, const CertificateOptions& options) {
  Bisection bisection{plate, validator, options, {}};
  if (!(margin_a >= 0.0) || !(margin_b >= 0.0)) {
    bisection.result.least_margin = std::min(margin_a, margin_b);
    bisection.result.where = margin_a >= 0.0 ? 1.0 : 0.0;
    bisection.result.invalid_sample = true;
    return bisection.result;
  }
  bisection.result.certified = bisection.certify(a, margin_a, 0.0, b, margin_b, 1.0, 0);
  return bisection.result;
}

PathMotionCertificate certify_path_motion(const Plate& plate,
                                          const ConfigurationValidator& validator,
                                          const std::vector<Configuration>& waypoints,
                                          const CertificateOptions& options) {
  PathMotionCertificate path;
  if (waypoints.empty()) return path;
  double margin = validator.margin(waypoints.front(), options.cap);
  path.evaluations = 1;
  path.certified = margin >= 0.0;
  path.least_margin = margin;
  for (std::size_t i = 0; path.certified && i + 1 < waypoints.size(); ++i) {
    const double next = validator.margin(waypoints[i + 1], options.cap);
    const MotionCertificate step =
        certify_motion(plate, validator, waypoints[i], margin, waypoints[i + 1], next, options);
    path.evaluations += 1 + step.evaluations;
    if (!step.certified || step.least_margin < path.least_margin) {
      path.certified = step.certified;
      path.least_margin = step.least_margin;
      path.step = i;
      path.where = step.where;
    }
    margin = next;
  }
  return path;
}

double blended_self_distance(const ControlPoints& a, double self_a, const ControlPoints& b,
                             double self_b) {
  if (tangent_cone_narrow(a, &b)) return std::numeric_limits<double>::infinity();
  return 0.5 * (self_a + self_b) - (b - a).colwise().norm().maxCoeff();
}

}  // namespace fprm
