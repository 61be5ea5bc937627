#include "fprm/validation/reference_comparison.hpp"

#include <algorithm>
#include <cmath>

namespace fprm {

namespace {

// Simpson intervals and samples for the dense Bézier evaluation (see the header).
constexpr int kDenseIntervals = 4000;
// Energy-error denominator floor, in units of B/L (the energy of curvature ~1/L): 1e-12 of it
// is far below any bent shape and far above the roundoff of a straight one (~1e-19 J).
constexpr double kEnergyFloor = 1e-12;

}  // namespace

ReferenceComparison compare_with_reference(const Plate& plate, const ControlPoints& bezier,
                                           const ReferenceSolution& reference) {
  Plate bezier_plate = plate;
  bezier_plate.control_points = static_cast<int>(bezier.cols());
  ReferenceComparison out;
  out.bezier_energy = ElasticEnergy(bezier_plate, kDenseIntervals).parts(bezier);
  const double reference_energy = reference.energy.total();
  // A straight, unloaded plate stores only roundoff: the floor keeps the ratio meaningful.
  const double floor = kEnergyFloor * plate.bending_stiffness() / plate.length;
  out.energy_error =
      std::abs(out.bezier_energy.total() - reference_energy) / std::max(reference_energy, floor);
  out.stretching_share = stretching_share(out.bezier_energy);

  const BezierCurve curve(bezier);
  const Eigen::Matrix2Xd midline = curve.sample(kDenseIntervals + 1);
  for (int k = 0; k <= kDenseIntervals; ++k) {
    const double u = static_cast<double>(k) / kDenseIntervals;
    const Eigen::Vector2d t = curve.evaluate(u, 1), dt = curve.evaluate(u, 2);
    const double speed = t.norm();
    out.max_strain = std::max(out.max_strain, std::abs(speed - plate.length) / plate.length);
    out.max_curvature = std::max(
        out.max_curvature, std::abs(t.x() * dt.y() - t.y() * dt.x()) / (speed * speed * speed));
  }
  out.curvature_overshoot = out.max_curvature / reference.max_curvature - 1.0;

  // Both midlines at the same N+1 equal arc-length fractions.
  const int segments = static_cast<int>(reference.nodes.cols()) - 1;
  const Eigen::Matrix2Xd ours = resample_by_arc_length(midline, segments);
  const Eigen::Matrix2Xd theirs = resample_by_arc_length(reference.nodes, segments);
  out.shape_error = (ours - theirs).colwise().norm().maxCoeff() / plate.length;
  return out;
}

}  // namespace fprm
