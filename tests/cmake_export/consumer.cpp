// Uses the installed library exactly as an outside project would.
#include <cmath>
#include <iostream>

#include <fprm/mechanics/elastic_limits.hpp>
#include <fprm/mechanics/equilibrium.hpp>

int main() {
  const fprm::Plate plate{0.5, 0.06, 0.0005, *fprm::material_preset("spring_steel"), 16};
  const fprm::EquilibriumSolver solver(plate);
  const fprm::Grasp grasp{0.45, 0.0, 0.0};
  const fprm::Equilibrium equilibrium = solver.solve(grasp);
  const bool admissible =
      fprm::check_elastic_limits(plate, grasp, equilibrium.control_points).admissible;
  std::cout << "consumer: energy " << equilibrium.energy.total() << " J, converged "
            << equilibrium.converged << ", stable " << equilibrium.stable << ", admissible "
            << admissible << "\n";
  const bool ok = equilibrium.converged && equilibrium.stable && admissible &&
                  std::isfinite(equilibrium.energy.total()) && equilibrium.energy.total() > 0;
  return ok ? 0 : 1;
}
