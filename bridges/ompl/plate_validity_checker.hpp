#pragma once
/// fprm's ConfigurationValidator as an OMPL StateValidityChecker.

#include <ompl/base/StateValidityChecker.h>

#include "fprm/planning/configuration_validator.hpp"

namespace fprm::ompl_bridge {

class PlateStateSpace;

/// A state is valid when its shape is an admissible equilibrium (PlateStateSpace::StateType) and
/// the validator accepts the configuration (collision, clearance, workspace). The validator must
/// outlive the checker. Thread-safe if the validator is.
class PlateValidityChecker : public ompl::base::StateValidityChecker {
 public:
  PlateValidityChecker(const ompl::base::SpaceInformationPtr& si,
                       const ConfigurationValidator& validator);

  bool isValid(const ompl::base::State* state) const override;

 private:
  const PlateStateSpace& plate_space_;
  const ConfigurationValidator& validator_;
};

}  // namespace fprm::ompl_bridge
