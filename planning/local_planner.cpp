#include "fprm/planning/local_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "fprm/mechanics/plate_shape.hpp"
#include "fprm/planning/configuration_motion.hpp"
#include "fprm/planning/motion_certificate.hpp"

namespace fprm {

std::string_view to_string(LocalPlanOutcome outcome) {
  switch (outcome) {
    case LocalPlanOutcome::success:
      return "success";
    case LocalPlanOutcome::rigid_motion_invalid:
      return "rigid motion invalid";
    case LocalPlanOutcome::inadmissible:
      return "inadmissible equilibrium";
    case LocalPlanOutcome::deformation_invalid:
      return "deformation invalid";
    case LocalPlanOutcome::snap_through:
      return "snap-through";
    case LocalPlanOutcome::shape_mismatch:
      return "shape mismatch";
    case LocalPlanOutcome::stopped:
      return "stopped";
  }
  return "unknown";
}

namespace {

LocalPlannerOptions with_cap(LocalPlannerOptions options) {
  if (!(options.certificate_cap > 0.0))
    options.certificate_cap = certificate_cap(options.resolution);
  return options;
}

// No self-contact and no damaging bend anywhere on the blend of a's shape into b's.
bool blend_admissible(const Plate& plate, const ShapeSolver& solver, const Configuration& a,
                      const Configuration& b) {
  return blended_self_distance(a.shape, shape_self_distance(plate, a.shape), b.shape,
                               shape_self_distance(plate, b.shape)) >= plate.thickness &&
         solver.blend_admissible(a.shape, b.shape);
}

}  // namespace

LocalPlanner::LocalPlanner(const Plate& plate, const ShapeSolver& solver,
                           const ConfigurationValidator& validator, LocalPlannerOptions options)
    : plate_(plate), solver_(solver), validator_(validator), options_(with_cap(options)) {}

LocalPath LocalPlanner::extend(const Configuration& from, const Grasp& grasp, const Pose& pose,
                               const TerminationCondition* stop) const {
  double margin = 0.0;
  return follow(from, grasp, pose, RigidCheck::valid_prefix, margin, stop);
}

double LocalPlanner::known_margin(const Configuration& configuration, double& margin) const {
  if (std::isnan(margin)) margin = validator_.margin(configuration, options_.certificate_cap);
  return margin;
}

LocalPath LocalPlanner::follow(const Configuration& from, const Grasp& grasp, const Pose& pose,
                               RigidCheck check, double& margin,
                               const TerminationCondition* stop) const {
  LocalPath path;
  path.configurations.push_back(from);
  // `from` is valid (the precondition), so its margin is computed only where a certificate
  // needs more than the lower bound 0: a motion whose other end's margin covers it alone
  // does not.
  margin = kUnknownMargin;
  path.outcome = rigid_phase(from, pose, check, path.configurations, margin);
  if (path.outcome == LocalPlanOutcome::success)
    path.outcome = grasp_phase(grasp, path.configurations, margin, path.solves, stop);
  return path;
}

LocalPath LocalPlanner::plan(const Configuration& from, const Configuration& to,
                             const TerminationCondition* stop) const {
  double margin = 0.0;
  LocalPath path = follow(from, to.grasp, to.pose, RigidCheck::all_coarse_to_fine, margin, stop);
  if (!path.success()) return path;
  const Configuration& reached = path.configurations.back();
  const double gap = displacement_bound(plate_, reached, to);
  if (max_control_point_distance(reached.shape, to.shape) > options_.shape_match_tolerance ||
      gap > options_.resolution) {
    path.outcome = LocalPlanOutcome::shape_mismatch;
  } else if (gap > 0.0) {
    // The last small step onto the node's own shape is certified like every other.
    CertificateOptions certificate;
    certificate.cap = options_.certificate_cap;
    certificate.stop = stop;
    const double to_margin = validator_.margin(to, options_.certificate_cap);
    const bool admissible = blend_admissible(plate_, solver_, reached, to);
    const MotionCertificate proof =
        admissible ? certify_motion(plate_, validator_, reached, known_margin(reached, margin), to,
                                    to_margin, certificate)
                   : MotionCertificate{};
    if (proof.certified)
      path.configurations.push_back(to);
    else
      path.outcome =
          proof.stopped ? LocalPlanOutcome::stopped : LocalPlanOutcome::deformation_invalid;
  }
  return path;
}

LocalPlanOutcome LocalPlanner::rigid_phase(const Configuration& from, const Pose& target,
                                           RigidCheck check, std::vector<Configuration>& out,
                                           double& margin) const {
  Configuration end = from;
  end.pose = target;
  const double total = displacement_bound(plate_, from, end);
  if (total == 0.0) return LocalPlanOutcome::success;
  // Uniform steps from the end-to-end bound; the bound is not exactly linear along the motion
  // (rotation chords), so refine until every consecutive pair satisfies it.
  auto steps = static_cast<std::size_t>(std::ceil(total / options_.resolution));
  std::vector<Configuration> grid;
  const Eigen::Matrix3Xd from_points = edge_control_points(plate_, from.shape, from.pose);
  for (;;) {
    grid.assign(1, from);
    bool fine = true;
    // displacement_bound of consecutive poses, each pose's points computed once.
    Eigen::Matrix3Xd previous = from_points;
    for (std::size_t k = 1; k <= steps && fine; ++k) {
      Configuration next = from;
      next.pose = k == steps ? target : interpolate(from.pose, target, double(k) / double(steps));
      Eigen::Matrix3Xd points = edge_control_points(plate_, from.shape, next.pose);
      fine = largest_column_distance(previous, points) <= options_.resolution;
      previous = std::move(points);
      grid.push_back(std::move(next));
    }
    if (fine) break;
    steps *= 2;
  }
  RigidCertification certification{*this, grid, check,
                                   std::vector<double>(grid.size(), kUnknownMargin), 0};
  certification.margins.front() = margin;
  certification.margins.back() = validator_.margin(grid.back(), options_.certificate_cap);
  if (check == RigidCheck::all_coarse_to_fine && !(certification.margins.back() >= 0.0))
    return LocalPlanOutcome::rigid_motion_invalid;
  const bool whole = certification.certify(0, grid.size() - 1);
  for (std::size_t k = 1; k <= certification.certified_to; ++k) out.push_back(grid[k]);
  margin = certification.margins[certification.certified_to];
  return whole ? LocalPlanOutcome::success : LocalPlanOutcome::rigid_motion_invalid;
}

bool LocalPlanner::RigidCertification::certify(std::size_t i, std::size_t j) {
  const Plate& plate = planner.plate_;
  const double margin_j = margins[j];
  const double speed = motion_speed_bound(plate, grid[i], grid[j]);
  // Only the start's margin can be unknown here; it is at least 0.
  if (margin_j >= 0.0 && (std::isnan(margins[i]) ? 0.0 : margins[i]) + margin_j >= speed) {
    certified_to = j;
    return true;
  }
  if (j == i + 1) {
    if (!(margin_j >= 0.0)) return false;
    CertificateOptions options;
    options.cap = planner.options_.certificate_cap;
    if (!certify_motion(plate, planner.validator_, grid[i],
                        planner.known_margin(grid[i], margins[i]), grid[j], margin_j, options)
             .certified)
      return false;
    certified_to = j;
    return true;
  }
  if (margin_j >= 0.0 && planner.known_margin(grid[i], margins[i]) + margin_j >= speed) {
    certified_to = j;
    return true;
  }
  const std::size_t middle = i + (j - i) / 2;
  margins[middle] = planner.validator_.margin(grid[middle], planner.options_.certificate_cap);
  if (!(margins[middle] >= 0.0)) {
    // Extending keeps the certified part before the invalid pose.
    if (check == RigidCheck::valid_prefix) certify(i, middle);
    return false;
  }
  if (!certify(i, middle)) return false;
  return certify(middle, j);
}

LocalPlanOutcome LocalPlanner::grasp_phase(const Grasp& target, std::vector<Configuration>& out,
                                           double& margin, std::size_t& solves,
                                           const TerminationCondition* stop) const {
  const Configuration start = out.back();  // the shape of `from`, at the target pose
  const double L = plate_.length;
  const double grasp_length =
      std::sqrt(std::pow(target.x1 - start.grasp.x1, 2) + std::pow(target.x3 - start.grasp.x3, 2) +
                std::pow(L * (target.theta - start.grasp.theta), 2));
  if (grasp_length == 0.0) return LocalPlanOutcome::success;
  CertificateOptions certificate;
  certificate.cap = options_.certificate_cap;
  certificate.stop = stop;
  if (!(known_margin(start, margin) >= 0.0)) return LocalPlanOutcome::rigid_motion_invalid;
  // Conservative advancement: `margin` is a lower bound of the current configuration's margin
  // (its own, or what is left of the last computed one after the motion since), and a step
  // whose points move less than it needs no check.
  double current_self = shape_self_distance(plate_, start.shape);
  double s = 0.0;
  double h = std::min(1.0, options_.resolution / grasp_length);
  const double h_min = options_.min_grasp_step / grasp_length;
  // Retries the step smaller; false when it already is the smallest.
  const auto shrink = [&](double factor) {
    if (h <= h_min) return false;
    h = std::max(h_min, h * factor);
    return true;
  };
  while (s < 1.0) {
    if (stop && stop->out_of_time()) return LocalPlanOutcome::stopped;
    const Configuration& current = out.back();
    const double s_next = std::min(1.0, s + h);
    Configuration candidate;
    candidate.grasp = s_next == 1.0 ? target : interpolate(start.grasp, target, s_next);
    candidate.pose = start.pose;
    // After the first step the path's equilibrium before `current` lets the solver
    // extrapolate to second order; the grasp path is one straight line.
    const std::size_t count = out.size();
    ShapeResult solved = s > 0.0 ? solver_.solve(candidate.grasp, current.shape, current.grasp,
                                                 {out[count - 2].shape, out[count - 2].grasp})
                                 : solver_.solve(candidate.grasp, current.shape, current.grasp);
    ++solves;
    if (!solved.admissible) return LocalPlanOutcome::inadmissible;
    candidate.shape = std::move(solved.shape);
    const double moved = displacement_bound(plate_, current, candidate);
    // Along a continuous branch the motion is about proportional to the grasp step, so the
    // next step is scaled by the measured motion (aiming below the resolution) instead of
    // halved or doubled blindly: fewer rejected solves per edge.
    const double scale = moved > 0.0
                             ? planner_tuning::kGraspStepTarget * options_.resolution / moved
                             : planner_tuning::kGraspStepMaxGrowth;
    if (moved > options_.resolution) {
      if (!shrink(std::min(0.5, scale))) return LocalPlanOutcome::snap_through;
      continue;
    }
    // One branch, both ways (an edge is used in either direction): moving the grasp back from
    // the new equilibrium must return to the old one. Past a fold the plate stays on the branch
    // it jumped to; from a bifurcation (a plate pulled taut) the two directions may choose
    // different equilibria.
    ++solves;
    if (!solver_.continues_to(current.grasp, candidate.shape, candidate.grasp, current.shape,
                              options_.shape_match_tolerance)) {
      if (!shrink(0.5)) return LocalPlanOutcome::snap_through;
      continue;
    }
    // No self-contact and no damaging bend on the way (the blend of the two shapes), then the
    // obstacles.
    const bool self_free = blended_self_distance(current.shape, current_self, candidate.shape,
                                                 solved.self_distance) >= plate_.thickness &&
                           solver_.blend_admissible(current.shape, candidate.shape);
    const double speed = motion_speed_bound(plate_, current, candidate);
    double candidate_margin = margin - speed;
    bool certified = self_free && candidate_margin >= 0.0;
    if (self_free && !certified) {
      candidate_margin = validator_.margin(candidate, options_.certificate_cap);
      if (candidate_margin < 0.0) return LocalPlanOutcome::deformation_invalid;
      certified = certify_motion(plate_, validator_, current, margin, candidate, candidate_margin,
                                 certificate)
                      .certified;
    }
    if (!certified) {
      // A proof the deadline cut short says nothing about the step.
      if (stop && stop->out_of_time()) return LocalPlanOutcome::stopped;
      if (!shrink(0.5)) return LocalPlanOutcome::deformation_invalid;
      continue;
    }
    margin = candidate_margin;
    current_self = solved.self_distance;
    out.push_back(std::move(candidate));
    s = s_next;
    h = std::min(1.0, h * std::clamp(scale, 1.0, planner_tuning::kGraspStepMaxGrowth));
  }
  return LocalPlanOutcome::success;
}

}  // namespace fprm
