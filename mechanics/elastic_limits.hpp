#pragma once
/// Elasticity limits of a deformation (paper section 3.1) and the membrane-locking indicator.

#include <string>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/geometry/midline_self_contact.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// Result of check_elastic_limits. Strains are dimensionless, curvatures in 1/m.
struct ElasticCheck {
  double max_strain = 0.0;       ///< max over u of |eps(u)| (eq. 1), the midline strain
  double max_curvature = 0.0;    ///< max over u of chi(u) (eq. 2)
  double strain_limit = 0.0;     ///< epsilon_max of the material (plane strain limit)
  double curvature_limit = 0.0;  ///< 2 epsilon_max / h (curvature limit)
  bool reachable = false;        ///< grasp_reachable(): the chord is at most L
  /// m: a lower bound of the least distance between two parts of the midline that are not
  /// neighbours (self_contact_options); h or more (or +infinity) when they stay apart.
  double self_distance = 0.0;
  /// self_distance < h: the plate's solid touches or crosses itself.
  bool self_contact = false;
  /// reachable && !self_contact && max_strain <= strain_limit && max_curvature <=
  /// curvature_limit.
  bool admissible = false;
  /// Empty when admissible; else each violated limit in plain words, joined by "; ", e.g.
  /// "curvature 31.2 1/m exceeds the limit 24 1/m".
  std::string reason;
};

/// How check_elastic_limits looks for self-contact (docs/mechanics.md, "Self-contact"): parts of
/// the midline less than pi / (4 kappa_max) apart along it (kappa_max = 2 eps_max / h, the
/// curvature limit) are neighbours, never compared; a polyline within h/10 of the midline is
/// compared, up to a distance of `cap` (by default max(h, L/20): the blend of two shapes a step
/// apart is then free of self-contact when their control points move by less than L/20 - h,
/// five of the planner's default resolutions L/100; planning/motion_certificate.hpp). Within the
/// curvature limit two points s <= pi / kappa_max apart along the midline are at least 2 s / pi
/// apart in space, so no pair of neighbours (nor of points between a neighbourhood and twice it)
/// can be closer than h: only a midline that folds back on itself is found.
SelfDistanceOptions self_contact_options(const Plate& plate, double cap = 0.0);

/// Default number of samples along u for check_elastic_limits: 257 (u = j/256). Curvature and
/// strain of a degree-n Bézier curve vary on a scale ~1/n in u, so this is several samples per
/// feature up to the paper's 50 control points.
inline constexpr int kElasticLimitSamples = 257;

/// Checks the deformation `points` (2 x (n+1)) of `plate` under `grasp` against the elastic
/// limits, evaluating eps and chi at `samples` >= 2 uniform parameters (ends included) by
/// de Casteljau on the hodographs. Thread-safe; no precomputation needed.
ElasticCheck check_elastic_limits(const Plate& plate, const Grasp& grasp,
                                  const ControlPoints& points, int samples = kElasticLimitSamples);

/// The same check of an equilibrium of the exact elastica: strain 0 (inextensible; the bending
/// strain kappa h / 2 is the curvature limit's), the curvature bounded over the whole curve from
/// the nodes' (largest |theta'| plus |n| / (2 B) times the node spacing), self-contact on the
/// nodes' polyline within its elastica_chord_error. Thread-safe.
ElasticCheck check_elastica_limits(const Plate& plate, const ElasticaSolution& solution);

/// Stretching share above which locking_suspected() fires on thin plates. Measured on the
/// spring-steel belt (L = 0.5 m, W = 0.06 m, h = 0.5 mm) at the grasps (0.4, 0.05, 0.5),
/// (0.45, 0, 0), (0.15, 0.16, pi): 8 control points 0.33–0.94, 10 points 0.011–0.022 (both
/// locked: energy 9–330 % above the converged value), 16 points 2.5e-6–4.6e-5, 24 points
/// 8e-7–9e-6 (converged to 1e-4). 1e-3 lies between, a factor > 10 from both groups.
inline constexpr double kLockingStretchingShare = 1e-3;

/// Factor c of the thickness term c (h/L)^2 of locking_threshold(). A converged (unlocked) shape
/// stores a physical stretching share of about 9 (h/L)^2 (the membrane strain that equilibrates
/// the bending moment; measured 1e-3–3.6e-3 at h = 10 mm, L = 0.5 m, 24 control points, where
/// 9 (h/L)^2 = 3.6e-3). 50 keeps a factor > 5 above that; on the belt 50 (h/L)^2 = 5e-5, so the
/// thin-plate threshold kLockingStretchingShare still decides there.
inline constexpr double kLockingThicknessFactor = 50.0;

/// Stretching share above which locking_suspected() fires for `plate`:
/// max(kLockingStretchingShare, kLockingThicknessFactor (h/L)^2), dimensionless.
double locking_threshold(const Plate& plate);

bool locking_suspected(const Plate& plate, const Equilibrium& equilibrium);

}  // namespace fprm
