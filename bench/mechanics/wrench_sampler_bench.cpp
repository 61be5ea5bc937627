// The wrench sampler against grasp-then-solve (docs/mechanics.md, "The wrench sampler"): how
// many stable, admissible equilibria each yields per second of CPU, and where they lie.
//   wrench:         WrenchSampler::sample in the planner's default grasp box (one integration a
//                   draw, kept if stable, uncrossed, within the curvature limit and the box);
//   grasp_bezier:   uniform grasps in that box (the planner's grasp streams) solved cold by the
//                   planner's EquilibriumShapeSolver at 16 control points, admissible as the
//                   planner decides;
//   grasp_elastica: the same grasps solved by ElasticaSolver::solve(grasp), admissible as the
//                   wrench sampler's judge decides.
// For each plate file (argument list, default: the bundled belt and the slot scene's plate) and
// sampler, `repetitions` batches (of `draws` draws, batch r from index r * draws on), one row
//   run,plate,sampler,repetition,drawn,kept,cpu_s,drawn_per_s,kept_per_s
// then one row per plate and sampler with the medians over the batches and the distribution of
// every batch's kept equilibria together (buckled: x1 < 0.8 L; tilted: |theta| > 1 rad)
//   median,plate,sampler,drawn_per_s,kept_per_s,kept_fraction,buckled_fraction,tilted_fraction
// and the ratios of the wrench sampler's medians to the others'
//   ratio,plate,over,drawn_per_s_ratio,kept_per_s_ratio
// Single-threaded; CPU time of the process (std::clock).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "fprm/io/plate_file.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/wrench_sampler.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"
#include "fprm/planning/planner_options.hpp"
#include "fprm/planning/random_streams.hpp"

namespace fprm {
namespace {

constexpr std::uint64_t kSeed = 1;
constexpr int kRepetitions = 5;

// One batch: how many were drawn and the grasps of those kept.
struct Batch {
  std::size_t drawn = 0;
  std::vector<Grasp> kept;
};

using Sampler = std::function<Batch(std::uint64_t first, std::size_t count)>;

struct Rates {
  double drawn_per_s = 0.0, kept_per_s = 0.0;
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

Grasp uniform_grasp(const GraspBounds& b, std::uint64_t index) {
  std::mt19937_64 engine = random_stream(kSeed, kGraspSampleStream, index);
  return Grasp{uniform(engine, b.min.x1, b.max.x1), uniform(engine, b.min.x3, b.max.x3),
               uniform(engine, b.min.theta, b.max.theta)};
}

Rates run(const std::string& plate_name, const char* name, const Sampler& sampler,
          std::size_t draws, double length) {
  std::vector<double> drawn_rates, kept_rates;
  std::size_t drawn = 0, kept = 0, buckled = 0, tilted = 0;
  for (int r = 0; r < kRepetitions; ++r) {
    const std::clock_t begin = std::clock();
    const Batch batch = sampler(static_cast<std::uint64_t>(r) * draws, draws);
    const double cpu = static_cast<double>(std::clock() - begin) / CLOCKS_PER_SEC;
    drawn_rates.push_back(static_cast<double>(batch.drawn) / cpu);
    kept_rates.push_back(static_cast<double>(batch.kept.size()) / cpu);
    std::printf("run,%s,%s,%d,%zu,%zu,%.4f,%.1f,%.1f\n", plate_name.c_str(), name, r, batch.drawn,
                batch.kept.size(), cpu, drawn_rates.back(), kept_rates.back());
    drawn += batch.drawn;
    kept += batch.kept.size();
    for (const Grasp& g : batch.kept) {
      buckled += g.x1 < 0.8 * length;
      tilted += std::abs(g.theta) > 1.0;
    }
  }
  const Rates rates{median(drawn_rates), median(kept_rates)};
  const double k = std::max<double>(1.0, static_cast<double>(kept));
  std::printf("median,%s,%s,%.1f,%.1f,%.4f,%.4f,%.4f\n", plate_name.c_str(), name,
              rates.drawn_per_s, rates.kept_per_s, static_cast<double>(kept) / drawn, buckled / k,
              tilted / k);
  std::fflush(stdout);
  return rates;
}

void bench_plate(const std::string& path) {
  Plate plate = read_plate_file(path).plate;
  plate.control_points = 16;
  // The file and its folder, e.g. "plates/spring_steel_belt.json", "slot/scene.json".
  const std::size_t slash = path.find_last_of('/');
  const std::size_t folder = slash == 0 || slash == std::string::npos
                                 ? std::string::npos
                                 : path.find_last_of('/', slash - 1);
  const std::string name = folder == std::string::npos ? path : path.substr(folder + 1);
  const GraspBounds bounds = default_grasp_bounds(plate);

  const ElasticaSolver elastica(plate);
  const WrenchSampler wrench(elastica);
  const Sampler by_wrench = [&](std::uint64_t first, std::size_t count) {
    WrenchSamples s = wrench.sample(kSeed, first, count, bounds);
    Batch b{s.drawn, {}};
    for (const ElasticaSolution& e : s.kept) b.kept.push_back(e.grasp);
    return b;
  };
  const EquilibriumShapeSolver bezier(plate);
  const Sampler by_bezier = [&](std::uint64_t first, std::size_t count) {
    Batch b{count, {}};
    for (std::uint64_t i = first; i < first + count; ++i) {
      const Grasp g = uniform_grasp(bounds, i);
      if (bezier.solve(g).admissible) b.kept.push_back(g);
    }
    return b;
  };
  const Sampler by_elastica = [&](std::uint64_t first, std::size_t count) {
    Batch b{count, {}};
    for (std::uint64_t i = first; i < first + count; ++i) {
      const Grasp g = uniform_grasp(bounds, i);
      if (wrench.judge(elastica.solve(g), bounds) == WrenchRejection::none) b.kept.push_back(g);
    }
    return b;
  };

  const Rates w = run(name, "wrench", by_wrench, 2000, plate.length);
  const Rates z = run(name, "grasp_bezier", by_bezier, 400, plate.length);
  const Rates e = run(name, "grasp_elastica", by_elastica, 200, plate.length);
  for (const auto& [over, rates] : {std::pair{"grasp_bezier", z}, std::pair{"grasp_elastica", e}})
    std::printf("ratio,%s,wrench/%s,%.2f,%.2f\n", name.c_str(), over,
                w.drawn_per_s / rates.drawn_per_s, w.kept_per_s / rates.kept_per_s);
}

}  // namespace
}  // namespace fprm

int main(int argc, char** argv) {
  std::vector<std::string> plates;
  for (int i = 1; i < argc; ++i) plates.emplace_back(argv[i]);
  if (plates.empty())
    plates = {FPRM_MESHES_DIR "/plates/spring_steel_belt.json", FPRM_MESHES_DIR "/slot/scene.json"};
  std::printf("run,plate,sampler,repetition,drawn,kept,cpu_s,drawn_per_s,kept_per_s\n");
  std::printf(
      "median,plate,sampler,drawn_per_s,kept_per_s,kept_fraction,buckled_fraction,"
      "tilted_fraction\n");
  std::printf("ratio,plate,over,drawn_per_s_ratio,kept_per_s_ratio\n");
  try {
    for (const std::string& path : plates) fprm::bench_plate(path);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "fprm_wrench_sampler_bench: %s\n", error.what());
    return 1;
  }
  return 0;
}
