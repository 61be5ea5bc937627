#include "planning/local_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <deque>
#include <utility>
#include <vector>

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
  }
  return "unknown";
}

namespace {

// Indices 0 .. n-1: the last, then the midpoints of ever finer halvings of the motion
// (breadth first), so that checks are spread over the whole motion from the start.
std::vector<std::size_t> coarse_to_fine(std::size_t n) {
  std::vector<std::size_t> order;
  if (n == 0) return order;
  order.reserve(n);
  order.push_back(n - 1);
  // Open intervals (lo, hi) of indices not yet ordered; lo = -1 stands before index 0.
  std::deque<std::pair<std::ptrdiff_t, std::ptrdiff_t>> open{{-1, std::ptrdiff_t(n) - 1}};
  while (!open.empty()) {
    const auto [lo, hi] = open.front();
    open.pop_front();
    if (hi - lo < 2) continue;
    const std::ptrdiff_t mid = lo + (hi - lo) / 2;
    order.push_back(std::size_t(mid));
    open.emplace_back(lo, mid);
    open.emplace_back(mid, hi);
  }
  return order;
}

}  // namespace

LocalPlanner::LocalPlanner(const Plate& plate, const ShapeSolver& solver,
                           const ConfigurationValidator& validator, LocalPlannerOptions options)
    : plate_(plate), solver_(solver), validator_(validator), options_(options) {}

LocalPath LocalPlanner::extend(const Configuration& from, const Grasp& grasp,
                               const Pose& pose) const {
  return follow(from, grasp, pose, RigidCheck::valid_prefix);
}

LocalPath LocalPlanner::follow(const Configuration& from, const Grasp& grasp, const Pose& pose,
                               RigidCheck check) const {
  LocalPath path;
  path.configurations.push_back(from);
  path.outcome = rigid_phase(from, pose, check, path.configurations);
  if (path.outcome == LocalPlanOutcome::success)
    path.outcome = grasp_phase(grasp, path.configurations, path.solves);
  return path;
}

LocalPath LocalPlanner::plan(const Configuration& from, const Configuration& to) const {
  LocalPath path = follow(from, to.grasp, to.pose, RigidCheck::all_coarse_to_fine);
  if (!path.success()) return path;
  const Configuration& reached = path.configurations.back();
  const double gap = displacement_bound(plate_, reached, to);
  if (max_control_point_distance(reached.shape, to.shape) > options_.shape_match_tolerance ||
      gap > options_.resolution)
    path.outcome = LocalPlanOutcome::shape_mismatch;
  else if (gap > 0.0)
    path.configurations.push_back(to);
  return path;
}

LocalPlanOutcome LocalPlanner::rigid_phase(const Configuration& from, const Pose& target,
                                           RigidCheck check,
                                           std::vector<Configuration>& out) const {
  Configuration end = from;
  end.pose = target;
  const double total = displacement_bound(plate_, from, end);
  if (total == 0.0) return LocalPlanOutcome::success;
  // Uniform steps from the end-to-end bound; the bound is not exactly linear along the motion
  // (rotation chords), so refine until every consecutive pair satisfies it.
  auto steps = static_cast<std::size_t>(std::ceil(total / options_.resolution));
  std::vector<Pose> poses;
  for (;;) {
    poses.clear();
    Configuration previous = from;
    bool fine = true;
    for (std::size_t k = 1; k <= steps && fine; ++k) {
      Configuration next = from;
      next.pose = k == steps ? target : interpolate(from.pose, target, double(k) / double(steps));
      fine = displacement_bound(plate_, previous, next) <= options_.resolution;
      poses.push_back(next.pose);
      previous = std::move(next);
    }
    if (fine) break;
    steps *= 2;
  }
  if (check == RigidCheck::all_coarse_to_fine) {
    std::vector<Pose> ordered;
    ordered.reserve(poses.size());
    for (const std::size_t k : coarse_to_fine(poses.size())) ordered.push_back(poses[k]);
    if (validator_.valid_prefix(from.shape, ordered) < ordered.size())
      return LocalPlanOutcome::rigid_motion_invalid;
  }
  const std::size_t valid = check == RigidCheck::all_coarse_to_fine
                                ? poses.size()
                                : validator_.valid_prefix(from.shape, poses);
  for (std::size_t k = 0; k < valid; ++k) {
    out.push_back(from);
    out.back().pose = poses[k];
  }
  return valid == poses.size() ? LocalPlanOutcome::success : LocalPlanOutcome::rigid_motion_invalid;
}

LocalPlanOutcome LocalPlanner::grasp_phase(const Grasp& target, std::vector<Configuration>& out,
                                           std::size_t& solves) const {
  const Configuration start = out.back();  // the shape of `from`, at the target pose
  const double L = plate_.length;
  const double grasp_length =
      std::sqrt(std::pow(target.x1 - start.grasp.x1, 2) + std::pow(target.x3 - start.grasp.x3, 2) +
                std::pow(L * (target.theta - start.grasp.theta), 2));
  if (grasp_length > 0.0) {
    double s = 0.0;
    double h = std::min(1.0, options_.resolution / grasp_length);
    while (s < 1.0) {
      const Configuration& current = out.back();
      const double s_next = std::min(1.0, s + h);
      Configuration candidate;
      candidate.grasp = s_next == 1.0 ? target : interpolate(start.grasp, target, s_next);
      candidate.pose = start.pose;
      ShapeResult solved = solver_.solve(candidate.grasp, current.shape, current.grasp);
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
        const double h_min = options_.min_grasp_step / grasp_length;
        if (h <= h_min) return LocalPlanOutcome::snap_through;
        h = std::max(h_min, h * std::min(0.5, scale));
        continue;
      }
      if (!validator_.is_valid(candidate)) return LocalPlanOutcome::deformation_invalid;
      out.push_back(std::move(candidate));
      s = s_next;
      h = std::min(1.0, h * std::clamp(scale, 1.0, planner_tuning::kGraspStepMaxGrowth));
    }
  }
  return LocalPlanOutcome::success;
}

}  // namespace fprm
