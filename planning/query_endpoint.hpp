#pragma once
/// What every planner does with the start and goal it is given (f-PRM and the OMPL bridge).

#include "fprm/planning/configuration_validator.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm {

/// `given` re-solved, warm-started from its shape (cold if the shape has no columns): the
/// configuration a path starts or ends with. Throws InputError naming `field` ("start" or
/// "goal") and the grasp if that equilibrium is not admissible or the configuration is not
/// valid, saying why.
Configuration checked_query_endpoint(const ShapeSolver& solver,
                                     const ConfigurationValidator& validator,
                                     const Configuration& given, const char* field);

/// Widens `bounds` to contain `grasp` (a query's grasps must be inside the sampled box).
void include_grasp(GraspBounds& bounds, const Grasp& grasp);

}  // namespace fprm
