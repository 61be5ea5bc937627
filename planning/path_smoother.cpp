#include "fprm/planning/path_smoother.hpp"

#include <algorithm>

#include "fprm/planning/random_streams.hpp"

namespace fprm {

namespace {

// Stream purpose of the shortcut pairs; distinct from the planner's own purposes by its value.
constexpr std::uint64_t kShortcutPurpose = 0x534d4f4f5448ULL;  // "SMOOTH"

// Per-waypoint energies and per-step lengths of a path, kept in step with splices.
struct ScoredPath {
  std::vector<Configuration> configurations;
  std::vector<double> energies;  // J, one per configuration
  std::vector<double> steps;     // m, one per step (configurations.size() - 1)
};

ScoredPath score(std::vector<Configuration> configurations, const Plate& plate,
                 const ShapeSolver& solver) {
  ScoredPath scored;
  scored.energies.reserve(configurations.size());
  for (const Configuration& configuration : configurations)
    scored.energies.push_back(solver.shape_energy(configuration.shape));
  for (std::size_t i = 0; i + 1 < configurations.size(); ++i)
    scored.steps.push_back(displacement_bound(plate, configurations[i], configurations[i + 1]));
  scored.configurations = std::move(configurations);
  return scored;
}

// Cost of steps [first, last) of a scored path (see PathQuality::cost).
double cost(const ScoredPath& path, std::size_t first, std::size_t last, double energy_scale) {
  double total = 0.0;
  for (std::size_t i = first; i < last; ++i)
    total += path.steps[i] * (1.0 + 0.5 * (path.energies[i] + path.energies[i + 1]) / energy_scale);
  return total;
}

double energy_scale(const Plate& plate, double energy_weight) {
  return plate.bending_stiffness() / plate.length / std::max(energy_weight, 1e-300);
}

// Replaces configurations [first, last] of `path` by `replacement` (which starts and ends there).
void splice(ScoredPath& path, std::size_t first, std::size_t last, ScoredPath replacement) {
  const auto at = [](auto& v, std::size_t i) { return v.begin() + static_cast<std::ptrdiff_t>(i); };
  path.configurations.erase(at(path.configurations, first), at(path.configurations, last + 1));
  path.configurations.insert(at(path.configurations, first), replacement.configurations.begin(),
                             replacement.configurations.end());
  path.energies.erase(at(path.energies, first), at(path.energies, last + 1));
  path.energies.insert(at(path.energies, first), replacement.energies.begin(),
                       replacement.energies.end());
  path.steps.erase(at(path.steps, first), at(path.steps, last));
  path.steps.insert(at(path.steps, first), replacement.steps.begin(), replacement.steps.end());
}

PathQuality quality(const ScoredPath& path, double scale) {
  PathQuality quality;
  for (double step : path.steps) quality.length += step;
  for (double energy : path.energies) quality.max_energy = std::max(quality.max_energy, energy);
  quality.cost = path.steps.empty() ? 0.0 : cost(path, 0, path.steps.size(), scale);
  return quality;
}

}  // namespace

PathQuality path_quality(const std::vector<Configuration>& path, const Plate& plate,
                         const ShapeSolver& solver, double energy_weight) {
  return quality(score(path, plate, solver), energy_scale(plate, energy_weight));
}

SmoothingResult smooth_path(const std::vector<Configuration>& path, const Plate& plate,
                            const LocalPlanner& planner, const ShapeSolver& solver,
                            const SmoothingOptions& options) {
  const double scale = energy_scale(plate, options.energy_weight);
  ScoredPath current = score(path, plate, solver);
  SmoothingResult result;
  result.before = quality(current, scale);
  std::mt19937_64 engine = random_stream(options.seed, kShortcutPurpose, 0);
  // Attempt 0 is the whole path; then random pairs at least two waypoints apart.
  for (std::size_t attempt = 0; attempt <= options.attempts; ++attempt) {
    const std::size_t size = current.configurations.size();
    if (size < 3) break;
    std::size_t first = 0, last = size - 1;
    if (attempt > 0) {
      std::uniform_int_distribution<std::size_t> pick(0, size - 1);
      first = pick(engine);
      last = pick(engine);
      if (first > last) std::swap(first, last);
      if (last - first < 2) continue;
    }
    ++result.attempts;
    LocalPath shortcut = planner.plan(current.configurations[first], current.configurations[last]);
    if (!shortcut.success() || shortcut.configurations.size() < 2) continue;
    // The local planner ends on the target's stored shape only to its matching tolerance; keep
    // the path's own configurations at the splice points so that start and goal stay exact, and
    // refuse the shortcut if that makes its last step longer than the resolution.
    shortcut.configurations.front() = current.configurations[first];
    shortcut.configurations.back() = current.configurations[last];
    ScoredPath replacement = score(std::move(shortcut.configurations), plate, solver);
    if (*std::max_element(replacement.steps.begin(), replacement.steps.end()) >
        planner.options().resolution)
      continue;
    const double old_cost = cost(current, first, last, scale);
    const double new_cost = cost(replacement, 0, replacement.steps.size(), scale);
    if (new_cost >= old_cost) continue;
    splice(current, first, last, std::move(replacement));
    ++result.shortcuts;
  }
  result.after = quality(current, scale);
  result.path = std::move(current.configurations);
  return result;
}

}  // namespace fprm
