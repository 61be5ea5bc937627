#include "fprm/bridges/ompl/plate_validity_checker.hpp"

#include <ompl/base/SpaceInformation.h>

#include "fprm/bridges/ompl/plate_state_space.hpp"

namespace fprm::ompl_bridge {

PlateValidityChecker::PlateValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                           const ConfigurationValidator& validator)
    : ompl::base::StateValidityChecker(si),
      plate_space_(*si->getStateSpace()->as<PlateStateSpace>()),
      validator_(validator) {}

bool PlateValidityChecker::isValid(const ompl::base::State* state) const {
  const auto* s = state->as<PlateStateSpace::StateType>();
  return s->admissible && s->shape.cols() > 0 &&
         validator_.is_valid(plate_space_.configuration(state));
}

}  // namespace fprm::ompl_bridge
