#include "fprm/mechanics/control_point_choice.hpp"

#include <array>

namespace fprm {

namespace {

struct SlendernessBand {
  double max_slenderness;  // L/h up to which `count` is used
  int count;
};

// bench/convergence thickness sweep (spring steel, L = 0.5 m, grasps of docs/mechanics.md),
// smallest count with energy error < 0.1 % on every grasp: 12 at L/h = 25; 14 at 50..500; 16 at
// 1000..25 000; 18 at 50 000..200 000. Band edges sit between measured points; below L/h = 50
// the count stays 14 (one step of margin). Beyond 2e5 (unmeasured) it stays 18: higher degrees
// make the Bézier Hessian too ill-conditioned to certify stability (docs/mechanics.md).
constexpr std::array<SlendernessBand, 2> kBands = {{{750.0, 14}, {30000.0, 16}}};
constexpr int kSlenderestCount = 18;

}  // namespace

int default_control_points(const Plate& plate) {
  const double slenderness = plate.length / plate.thickness;
  for (const SlendernessBand& band : kBands)
    if (slenderness <= band.max_slenderness) return band.count;
  return kSlenderestCount;
}

}  // namespace fprm
