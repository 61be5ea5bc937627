#include "fprm/planning/shape_solver.hpp"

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
  return compute_continued(grasp, warm_start, warm_grasp);
}

ShapeResult ShapeSolver::compute_continued(const Grasp& grasp, const ControlPoints& warm_start,
                                           const Grasp& /*warm_grasp*/) const {
  return compute(grasp, &warm_start);
}

}  // namespace fprm
