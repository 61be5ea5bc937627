#pragma once
/// The certificate that a motion between two configurations stays valid all the way
/// (docs/path-format.md, "Certificate"): margins at the ends, a bound on the speed of the
/// plate's points in between, and bisection where they do not suffice.

#include <cstddef>
#include <limits>
#include <vector>

#include "fprm/planning/configuration.hpp"
#include "fprm/planning/configuration_validator.hpp"
#include "fprm/planning/termination_condition.hpp"

namespace fprm {

/// How certify_motion works.
struct CertificateOptions {
  /// m: margins are asked up to this (ConfigurationValidator::margins). A step whose speed bound
  /// is below twice the cap is certified at once by two margins at the cap. > 0.
  double cap = 0.0;
  /// Halvings of a step before its motion is declared uncertifiable: the bound is then too
  /// close to the obstacles at a scale of 2^-max_depth of the step.
  int max_depth = 16;
  /// The planner's deadline: once stop->out_of_time(), the bisection gives up (not certified,
  /// MotionCertificate::stopped). Near an obstacle a certificate can take 2^max_depth margins.
  const TerminationCondition* stop = nullptr;
};

/// What certify_motion proved.
struct MotionCertificate {
  bool certified = false;
  /// m: a lower bound of the margin of every configuration of the motion when certified; when
  /// not, the margin of the first invalid configuration met (kInvalid) or, when the bisection
  /// ran out of depth, the (negative) bound where it did.
  double least_margin = std::numeric_limits<double>::infinity();
  double where = 0.0;           ///< fraction s of the motion at which least_margin holds
  bool invalid_sample = false;  ///< not certified because a configuration met is invalid
  bool stopped = false;         ///< not certified because CertificateOptions::stop ran out
  std::size_t evaluations = 0;  ///< configurations of the motion whose margin was computed
};

/// Certifies the motion from `a` to `b` (interpolate(Configuration)) against `validator`:
/// with margins m_a, m_b >= 0 and the speed bound delta (motion_speed_bound), every
/// configuration at s has margin >= max(m_a - s delta, m_b - (1 - s) delta) >= (m_a + m_b -
/// delta) / 2, because margins are 1-Lipschitz in the largest point motion. Where that is
/// negative the motion is halved at its midpoint (its margin computed) and each half certified
/// the same way, up to options.max_depth times. `margin_a`, `margin_b` are the ends' margins as
/// validator.margin(., options.cap) gives them. Deterministic; thread-safe if the validator is.
MotionCertificate certify_motion(const Plate& plate, const ConfigurationValidator& validator,
                                 const Configuration& a, double margin_a, const Configuration& b,
                                 double margin_b, const CertificateOptions& options);

/// The certificate of a whole path's motion: every step's (certify_motion, margins computed at
/// every waypoint), the least margin and where it holds.
struct PathMotionCertificate {
  bool certified = false;
  double least_margin = std::numeric_limits<double>::infinity();  ///< m, over all steps
  std::size_t step = 0;  ///< the step (from this waypoint) where least_margin holds, or fails
  double where = 0.0;    ///< fraction of that step
  std::size_t evaluations = 0;  ///< margins computed, waypoints included
};
PathMotionCertificate certify_path_motion(const Plate& plate,
                                          const ConfigurationValidator& validator,
                                          const std::vector<Configuration>& waypoints,
                                          const CertificateOptions& options);

/// A lower bound (m) of the self-distance (elastic_limits.hpp: self_contact_options) of every
/// shape of the control-point blend from `a` to `b`, given the ends' self-distances: +infinity
/// when the tangent cone of both shapes together is narrow (no blend can fold back), else
/// (self_a + self_b) / 2 - max_j |b_j - a_j|, since a pair's distance changes by at most twice
/// the largest control-point motion. The shapes share their control-point count.
double blended_self_distance(const ControlPoints& a, double self_a, const ControlPoints& b,
                             double self_b);

}  // namespace fprm
