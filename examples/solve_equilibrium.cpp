// One equilibrium of a spring-steel belt whose ends are pushed 5 cm together (it buckles), its
// energy and whether it stays within the elastic limits (docs/mechanics.md).
#include <fprm/fprm.hpp>
#include <iostream>

int main() {
  fprm::PlateSpec spec;
  spec.plate = {0.5, 0.06, 0.0005, *fprm::material_preset("spring_steel"), 16};
  const fprm::PlateSolution solution = fprm::solve_plate(spec, fprm::Grasp{0.45, 0.0, 0.0});
  const fprm::ControlPoints& points = solution.equilibrium.control_points;
  std::cout << "energy " << solution.equilibrium.energy.total() << " J, max curvature "
            << solution.check.max_curvature << " 1/m (limit " << solution.check.curvature_limit
            << "), " << (solution.check.admissible ? "admissible" : solution.check.reason)
            << "; middle control point (" << points(0, points.cols() / 2) << ", "
            << points(1, points.cols() / 2) << ") m\n";
  return solution.converged_and_stable() && solution.check.admissible ? 0 : 1;
}
