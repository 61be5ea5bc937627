#pragma once
/// fprm's quasi-static local planner as an OMPL MotionValidator: an OMPL edge means what an
/// f-PRM edge means (docs/ompl.md).

#include <ompl/base/MotionValidator.h>
#include <array>
#include <atomic>
#include <cstdint>

#include "fprm/planning/local_planner.hpp"

namespace fprm::ompl_bridge {

class PlateStateSpace;

/// checkMotion(s1, s2) is true when s2 is valid (the space information's validity checker) and
/// LocalPlanner::plan(s1, s2) succeeds: the rigid motion with s1's shape, then the grasp path at
/// s2's pose on s1's equilibrium branch, every configuration checked, ending in s2's stored shape
/// (a shape mismatch, s2 on another branch, makes the motion invalid). The motion from s2 back to
/// s1 is the reverse of LocalPlanner::plan(s2, s1), which OMPL's bidirectional planners rely on
/// only through the path conversion (solution_path.hpp), which replays each edge in whichever
/// direction was checked. With `lastValid` (KPIECE and others), a failed motion also reports the
/// last configuration LocalPlanner::extend() reached toward s2, if the local plan to it from s1
/// succeeds (so that the planner may keep it as an edge), and the fraction of the metric distance
/// it covers. The local planner must outlive the validator. Thread-safe if it is; counts its
/// motions both in OMPL's counters (not atomic, as in OMPL's own validators) and atomically.
class LocalPlannerMotionValidator : public ompl::base::MotionValidator {
 public:
  LocalPlannerMotionValidator(const ompl::base::SpaceInformationPtr& si,
                              const LocalPlanner& planner);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  /// Motions checked and found valid so far; safe to read while another thread plans.
  std::uint64_t motions() const { return motions_.load(std::memory_order_relaxed); }
  std::uint64_t valid_motions() const { return valid_motions_.load(std::memory_order_relaxed); }
  /// Motions refused because their end state is not valid (not admissible, or in collision).
  std::uint64_t invalid_targets() const { return invalid_targets_.load(std::memory_order_relaxed); }
  /// Local plans (of motions whose end state is valid) that ended in `outcome`.
  std::uint64_t outcomes(LocalPlanOutcome outcome) const {
    return outcomes_[std::size_t(outcome)].load(std::memory_order_relaxed);
  }

 private:
  bool plan(const ompl::base::State* s1, const ompl::base::State* s2) const;

  const PlateStateSpace& plate_space_;
  const LocalPlanner& planner_;
  mutable std::atomic<std::uint64_t> motions_{0}, valid_motions_{0}, invalid_targets_{0};
  mutable std::array<std::atomic<std::uint64_t>, kLocalPlanOutcomes> outcomes_{};
};

}  // namespace fprm::ompl_bridge
