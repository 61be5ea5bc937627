#include "fprm/validation/midline_gap.hpp"

#include <algorithm>
#include <cmath>

#include "fprm/mechanics/arc_length_resampling.hpp"

namespace fprm {

namespace {

// Energy-error denominator floor, in units of B/L (the energy of curvature ~1/L): 1e-12 of it
// is far below any bent shape and far above the roundoff of a straight one (~1e-19 J).
constexpr double kEnergyFloor = 1e-12;

}  // namespace

MidlineSummary summary_of(const ReferenceSolution& reference) {
  return {reference.nodes, reference.energy.total(), reference.max_curvature};
}

MidlineSummary summary_of(const ElasticaSolution& exact) {
  return {exact.nodes, exact.energy, exact.max_curvature};
}

MidlineGap midline_gap(const Plate& plate, const MidlineSummary& model,
                       const MidlineSummary& truth) {
  MidlineGap gap;
  const double floor = kEnergyFloor * plate.bending_stiffness() / plate.length;
  gap.energy_error = (model.energy - truth.energy) / std::max(truth.energy, floor);
  gap.curvature_error = model.max_curvature / truth.max_curvature - 1.0;
  const int segments = static_cast<int>(std::min(model.nodes.cols(), truth.nodes.cols())) - 1;
  const Eigen::Matrix2Xd ours = resample_by_arc_length(model.nodes, segments);
  const Eigen::Matrix2Xd theirs = resample_by_arc_length(truth.nodes, segments);
  gap.shape_error = (ours - theirs).colwise().norm().maxCoeff() / plate.length;
  return gap;
}

}  // namespace fprm
