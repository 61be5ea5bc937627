// The self-contact search (geometry/midline_self_contact.hpp) that runs on every equilibrium
// the planner solves: 16-point midlines of meshes/box's aluminium plate (L 0.6 m, h 0.3 mm;
// neighbourhood pi / (4 kappa_max), polyline within h/10, cap L/20), arcs turning 1 to 6 rad
// plus a wave of growing amplitude, so that the polyline has from tens to ~1,000 segments.
// Part of fprm_geometry_bench (--benchmark_filter=SelfDistance).

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fprm/geometry/midline_self_contact.hpp"

namespace fprm::bench {
namespace {

void BM_SelfDistance(benchmark::State& state) {
  constexpr double kLength = 0.6, kThickness = 0.0003, kCurvatureLimit = 2 * 0.0042 / kThickness;
  std::vector<BezierCurve> shapes;
  for (int t = 0; t < 64; ++t) {
    const double turning = 1.0 + 5.0 * t / 63, radius = kLength / turning;
    const double wave = 0.002 * (t % 8);
    ControlPoints p(2, 16);
    for (int i = 0; i < 16; ++i) {
      const double a = turning * i / 15;
      p.col(i) << radius * std::sin(a), radius * (1 - std::cos(a)) + wave * std::sin(3.0 * i);
    }
    shapes.emplace_back(p);
  }
  SelfDistanceOptions options;
  options.neighbourhood = std::numbers::pi / (2.0 * kCurvatureLimit);
  options.tolerance = 0.1 * kThickness;
  options.cap = kLength / 20;
  std::size_t i = 0;
  for (auto _ : state)
    benchmark::DoNotOptimize(self_distance(shapes[i++ % shapes.size()], options));
}

BENCHMARK(BM_SelfDistance)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace fprm::bench
