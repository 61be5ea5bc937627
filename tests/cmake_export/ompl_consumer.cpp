// Uses the installed OMPL bridge as an outside project would: an fprm state space in OMPL.
#include <ompl/base/ScopedState.h>
#include <iostream>

#include <fprm/bridges/ompl/planner_names.hpp>
#include <fprm/bridges/ompl/plate_state_space.hpp>
#include <fprm/planning/equilibrium_shape_solver.hpp>

int main() {
  const fprm::Plate plate{0.5, 0.06, 0.0005, *fprm::material_preset("spring_steel"), 16};
  const fprm::EquilibriumShapeSolver solver(plate);
  const Eigen::AlignedBox3d workspace(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  auto space = std::make_shared<fprm::ompl_bridge::PlateStateSpace>(
      plate, solver, fprm::default_grasp_bounds(plate), workspace);
  space->setup();
  ompl::base::ScopedState<> state(space);
  state.random();
  const bool admissible = state->as<fprm::ompl_bridge::PlateStateSpace::StateType>()->admissible;
  std::cout << "ompl_consumer: " << fprm::ompl_bridge::planner_names().size()
            << " planners; a random state is admissible: " << admissible << "\n";
  return admissible ? 0 : 1;
}
