#include "fprm/validation/bezier_measures.hpp"

#include <algorithm>
#include <cmath>

namespace fprm {

namespace {

// Simpson intervals and samples for the dense Bézier evaluation (see the header).
constexpr int kDenseIntervals = 4000;

}  // namespace

BezierMeasures measure_bezier(const Plate& plate, const ControlPoints& bezier) {
  Plate bezier_plate = plate;
  bezier_plate.control_points = static_cast<int>(bezier.cols());
  BezierMeasures out;
  out.energy = ElasticEnergy(bezier_plate, kDenseIntervals).parts(bezier);
  out.stretching_share = stretching_share(out.energy);
  out.midline.energy = out.energy.total();

  const BezierCurve curve(bezier);
  out.midline.nodes = curve.sample(kDenseIntervals + 1);
  for (int k = 0; k <= kDenseIntervals; ++k) {
    const double u = static_cast<double>(k) / kDenseIntervals;
    const Eigen::Vector2d t = curve.evaluate(u, 1), dt = curve.evaluate(u, 2);
    const double speed = t.norm();
    out.max_strain = std::max(out.max_strain, std::abs(speed - plate.length) / plate.length);
    out.midline.max_curvature =
        std::max(out.midline.max_curvature,
                 std::abs(t.x() * dt.y() - t.y() * dt.x()) / (speed * speed * speed));
  }
  return out;
}

}  // namespace fprm
