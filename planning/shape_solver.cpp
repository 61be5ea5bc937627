#include "planning/shape_solver.hpp"

namespace fprm {

ShapeResult ShapeSolver::solve(const Grasp& grasp) const {
  solves_.fetch_add(1, std::memory_order_relaxed);
  return compute(grasp, nullptr);
}

ShapeResult ShapeSolver::solve(const Grasp& grasp, const ControlPoints& warm_start) const {
  solves_.fetch_add(1, std::memory_order_relaxed);
  return compute(grasp, &warm_start);
}

}  // namespace fprm
