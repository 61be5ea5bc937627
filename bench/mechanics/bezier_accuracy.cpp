// The Bézier model against the exact elastica (docs/mechanics.md, "Accuracy of the Bézier
// model"): for each bundled plate at its control-point count and each grasp family (arcs,
// end-shortening buckles from x1 = 0.2 L to 0.99 L, S-shapes, tilted ends, U-turns), one row
//   csv,plate,family,x1/L,x3/L,theta,control_points,converged_stable,U_bezier,U_exact,
//       energy_error,shape_error/L,max_curvature_error
// with the energy error (U_bezier - U_exact) / U_exact (U_bezier integrated densely), the shape
// error the largest distance of the two midlines at equal fractions of arc length, and the
// relative error of the largest curvature (validation/midline_gap.hpp). Both models start from
// their default starts.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/validation/bezier_measures.hpp"
#include "fprm/validation/midline_gap.hpp"

namespace fprm {
namespace {

struct Case {
  const char* family;
  double x1, x3, theta;  // x1 and x3 in units of L
};

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const double turn : {1.0, 2.0, std::numbers::pi})
    out.push_back({"arc", std::sin(turn) / turn, (1.0 - std::cos(turn)) / turn, turn});
  for (const double x1 : {0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 0.95, 0.99})
    out.push_back({"buckle", x1, 0.0, 0.0});
  for (const Case c : {Case{"s_shape", 0.7, 0.2, 0.0}, Case{"s_shape", 0.5, 0.3, 0.0},
                       Case{"s_shape", 0.8, -0.3, 0.0}})
    out.push_back(c);
  for (const Case c : {Case{"tilted", 0.6, 0.1, 0.5}, Case{"tilted", 0.8, 0.05, 0.5},
                       Case{"tilted", 0.4, 0.2, 1.2}, Case{"tilted", 0.5, -0.1, -0.8}})
    out.push_back(c);
  for (const Case c :
       {Case{"u_turn", 0.3, 0.32, std::numbers::pi}, Case{"u_turn", 0.1, 0.3, std::numbers::pi},
        Case{"u_turn", 0.5, 0.25, std::numbers::pi}})
    out.push_back(c);
  return out;
}

void table(const char* name, const Plate& plate) {
  const EquilibriumSolver bezier(plate);
  const ElasticaSolver exact(plate);
  const double length = plate.length;
  for (const Case& c : cases()) {
    const Grasp grasp{c.x1 * length, c.x3 * length, c.theta};
    const Equilibrium b = bezier.solve(grasp);
    const ElasticaSolution e = exact.solve(grasp);
    const BezierMeasures measures = measure_bezier(plate, b.control_points);
    const MidlineGap gap = midline_gap(plate, measures.midline, summary_of(e));
    std::printf("csv,%s,%s,%.3f,%.3f,%.4f,%d,%d,%.6g,%.6g,%.2e,%.2e,%.2e\n", name, c.family, c.x1,
                c.x3, c.theta, plate.control_points, b.converged && b.stable && e.stable,
                measures.midline.energy, e.energy, gap.energy_error, gap.shape_error,
                gap.curvature_error);
  }
}

}  // namespace
}  // namespace fprm

int main() {
  using fprm::Plate;
  std::printf(
      "csv,plate,family,x1/L,x3/L,theta,control_points,converged_stable,U_bezier,U_exact,"
      "energy_error,shape_error/L,max_curvature_error\n");
  fprm::table("belt", Plate{0.5, 0.06, 0.0005, *fprm::material_preset("spring_steel"), 16});
  fprm::table("box", Plate{0.6, 0.08, 0.0003, *fprm::material_preset("aluminum"), 16});
  fprm::table("belt_24", Plate{0.5, 0.06, 0.0005, *fprm::material_preset("spring_steel"), 24});
  return 0;
}
