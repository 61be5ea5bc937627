#include "fprm/mechanics/recent_equilibria.hpp"

#include <array>
#include <atomic>

namespace fprm {

namespace {

// The planner's grasp phase alternates a step and its branch test (two results), and retries
// a rejected step from the result before: 4 entries hold every start it uses.
constexpr int kRecentEquilibria = 4;

struct Entry {
  std::uint64_t solver = 0;  // 0: empty (identities start at 1)
  std::uint64_t used = 0;    // when last remembered or recalled
  ControlPoints points;
  Eigen::VectorXd gradient;
  StabilityFactor factor;
};

struct Recent {
  std::array<Entry, kRecentEquilibria> entries;
  std::uint64_t clock = 0;
};

thread_local Recent recent;

}  // namespace

std::uint64_t new_solver_identity() {
  static std::atomic<std::uint64_t> last{0};
  return last.fetch_add(1, std::memory_order_relaxed) + 1;
}

void remember_equilibrium(std::uint64_t solver, const ControlPoints& points,
                          const Eigen::VectorXd& gradient, const StabilityFactor& factor) {
  // The least recently used entry gives way: a start used again and again (a fan of steps
  // from one equilibrium) stays.
  Entry* entry = &recent.entries[0];
  for (Entry& candidate : recent.entries)
    if (candidate.used < entry->used) entry = &candidate;
  entry->solver = solver;
  entry->used = ++recent.clock;
  entry->points = points;
  entry->gradient = gradient;
  entry->factor = factor;
}

bool recall_equilibrium(std::uint64_t solver, const ControlPoints& points,
                        Eigen::VectorXd& gradient, StabilityFactor& factor) {
  for (Entry& entry : recent.entries)
    if (entry.solver == solver && entry.points.cols() == points.cols() && entry.points == points) {
      entry.used = ++recent.clock;
      gradient = entry.gradient;
      factor = entry.factor;
      return true;
    }
  return false;
}

}  // namespace fprm
