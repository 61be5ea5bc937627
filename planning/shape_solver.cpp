#include "fprm/planning/shape_solver.hpp"

#include "fprm/planning/configuration.hpp"

namespace fprm {

ShapeResult ShapeSolver::solve(const Grasp& grasp) const {
  solves_.fetch_add(1, std::memory_order_relaxed);
  return compute(grasp, nullptr);
}

ShapeResult ShapeSolver::solve(const Grasp& grasp, const ControlPoints& warm_start) const {
  solves_.fetch_add(1, std::memory_order_relaxed);
  return compute(grasp, &warm_start);
}

ShapeResult ShapeSolver::solve(const Grasp& grasp, const ControlPoints& warm_start,
                               const Grasp& warm_grasp) const {
  solves_.fetch_add(1, std::memory_order_relaxed);
  return compute_continued(grasp, warm_start, warm_grasp, nullptr);
}

ShapeResult ShapeSolver::solve(const Grasp& grasp, const ControlPoints& warm_start,
                               const Grasp& warm_grasp, const EarlierShape& earlier) const {
  solves_.fetch_add(1, std::memory_order_relaxed);
  return compute_continued(grasp, warm_start, warm_grasp, &earlier);
}

bool ShapeSolver::continues_to(const Grasp& grasp, const ControlPoints& warm_start,
                               const Grasp& warm_grasp, const ControlPoints& expected,
                               double tolerance) const {
  solves_.fetch_add(1, std::memory_order_relaxed);
  return compute_continues_to(grasp, warm_start, warm_grasp, expected, tolerance);
}

bool ShapeSolver::compute_continues_to(const Grasp& grasp, const ControlPoints& warm_start,
                                       const Grasp& warm_grasp, const ControlPoints& expected,
                                       double tolerance) const {
  const ShapeResult result = compute_continued(grasp, warm_start, warm_grasp, nullptr);
  return result.admissible && max_control_point_distance(result.shape, expected) <= tolerance;
}

ShapeResult ShapeSolver::compute_continued(const Grasp& grasp, const ControlPoints& warm_start,
                                           const Grasp& /*warm_grasp*/,
                                           const EarlierShape* /*earlier*/) const {
  return compute(grasp, &warm_start);
}

bool ShapeSolver::blend_admissible(const ControlPoints&, const ControlPoints&) const {
  return true;
}

double ShapeSolver::shape_energy(const ControlPoints&) const { return 0.0; }

}  // namespace fprm
