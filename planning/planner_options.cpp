#include "fprm/planning/planner_options.hpp"

#include <stdexcept>

namespace fprm {

GraspBounds default_grasp_bounds(const Plate& plate) {
  using namespace planner_tuning;
  const double L = plate.length;
  return GraspBounds{Grasp{kGraspX1Min * L, -kGraspX3Abs * L, -kGraspThetaAbs},
                     Grasp{kGraspX1Max * L, kGraspX3Abs * L, kGraspThetaAbs}};
}

namespace {

bool is_empty(const GraspBounds& b) {
  return b.min.x1 == b.max.x1 && b.min.x3 == b.max.x3 && b.min.theta == b.max.theta;
}

}  // namespace

std::string_view to_string(PlannerStrategy strategy) {
  switch (strategy) {
    case PlannerStrategy::fprm:
      return "fprm";
    case PlannerStrategy::paper:
      return "paper";
    case PlannerStrategy::trees:
      return "trees";
  }
  return "unknown";
}

std::string_view to_string(GraspSampling sampling) {
  switch (sampling) {
    case GraspSampling::grasp:
      return "grasp";
    case GraspSampling::wrench:
      return "wrench";
  }
  return "unknown";
}

std::string_view to_string(TreeSteps steps) {
  switch (steps) {
    case TreeSteps::wrench:
      return "wrench";
    case TreeSteps::straight:
      return "straight";
  }
  return "unknown";
}

PlannerOptions resolved(const PlannerOptions& options, const Plate& plate) {
  using namespace planner_tuning;
  PlannerOptions out = options;
  if (out.resolution <= 0.0) out.resolution = kResolutionFraction * plate.length;
  if (out.shape_match_tolerance <= 0.0)
    out.shape_match_tolerance = kShapeMatchFraction * plate.length;
  if (is_empty(out.grasp_bounds)) out.grasp_bounds = default_grasp_bounds(plate);
  if (out.workspace.isEmpty())
    throw std::invalid_argument("PlannerOptions: the workspace box is empty");
  if (out.grasps_per_step == 0 || out.poses_per_grasp == 0 || out.neighbors == 0)
    throw std::invalid_argument(
        "PlannerOptions: grasps_per_step, poses_per_grasp and neighbors must be > 0");
  if (!(out.tree_share >= 0.0 && out.tree_share < 1.0))
    throw std::invalid_argument("PlannerOptions: tree_share must be in [0, 1)");
  return out;
}

LocalPlannerOptions local_planner_options(const PlannerOptions& o) {
  return LocalPlannerOptions{o.resolution, o.shape_match_tolerance,
                             planner_tuning::kMinGraspStepFraction * o.resolution,
                             certificate_cap(o.resolution)};
}

double certificate_cap(double resolution) {
  return planner_tuning::kCertificateCapFactor * resolution;
}

}  // namespace fprm
