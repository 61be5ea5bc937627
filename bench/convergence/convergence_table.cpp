// Convergence study (issue 2, docs/mechanics.md): for the spring-steel belt and the study grasps,
// the Bézier equilibrium at each control-point count against the high-resolution reference.
// Prints CSV rows (prefix "csv,"), then a human table, then the thickness sweep behind
// default_control_points(). Not a timing benchmark: run it as a plain program.

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "fprm/mechanics/control_point_choice.hpp"
#include "fprm/validation/convergence_study.hpp"
#include "fprm/validation/reference_comparison.hpp"

namespace {

using namespace fprm;

struct Row {
  std::string grasp;
  int count;
  double energy, reference_energy;
  ReferenceComparison error;
  bool converged, stable;
};

fprm::Plate belt(double thickness, int control_points) {
  return Plate{0.5, 0.06, thickness, *material_preset("spring_steel"), control_points};
}

std::vector<Row> study(double thickness, const std::vector<int>& counts) {
  std::vector<Row> rows;
  for (const StudyGrasp& g : study_grasps()) {
    const ReferenceSolution reference = solve_reference(belt(thickness, 5), g.grasp);
    for (const int count : counts) {
      const StudyPoint p = study_point(belt(thickness, count), g.grasp, reference);
      rows.push_back({g.name, count, p.equilibrium.energy.total(), reference.energy.total(),
                      p.error, p.equilibrium.converged, p.equilibrium.stable});
    }
  }
  return rows;
}

}  // namespace

int main() {
  const std::vector<int> counts = {5, 6, 8, 10, 12, 16, 20, 24, 32, 40, 50};
  std::printf(
      "csv,thickness_m,grasp,control_points,energy_J,reference_energy_J,energy_error,"
      "shape_error_over_L,stretching_share,max_strain,max_curvature,reference_max_curvature,"
      "curvature_overshoot,converged,stable\n");
  for (const double h : {0.0005, 0.005}) {
    const std::vector<Row> rows = study(h, counts);
    for (const Row& r : rows)
      std::printf("csv,%g,%s,%d,%.6g,%.6g,%.3e,%.3e,%.3e,%.3e,%.4g,%.4g,%+.3f,%d,%d\n", h,
                  r.grasp.c_str(), r.count, r.energy, r.reference_energy, r.error.energy_error,
                  r.error.shape_error, r.error.stretching_share, r.error.max_strain,
                  r.error.max_curvature, r.error.max_curvature / (1 + r.error.curvature_overshoot),
                  r.error.curvature_overshoot, r.converged, r.stable);
    std::printf("\nh = %g mm (L/h = %.0f)\n", h * 1e3, 0.5 / h);
    std::printf("%-12s %4s %12s %12s %10s %10s %8s %9s %9s\n", "grasp", "n+1", "U (J)", "U_ref (J)",
                "dU/U", "shape/L", "stretch", "max eps", "chi over");
    for (const Row& r : rows)
      std::printf("%-12s %4d %12.5g %12.5g %10.2e %10.2e %8.3f %9.2e %+8.0f%%\n", r.grasp.c_str(),
                  r.count, r.energy, r.reference_energy, r.error.energy_error, r.error.shape_error,
                  r.error.stretching_share, r.error.max_strain, 100 * r.error.curvature_overshoot);
  }

  std::printf(
      "\nThickness sweep: smallest count whose energy error is below the bound on every "
      "study grasp\n");
  std::printf(
      "csv_sweep,thickness_m,length_over_thickness,count_1pct,count_0.1pct,"
      "default_control_points\n");
  const std::vector<int> sweep_counts = {8, 10, 12, 14, 16, 18, 20, 24, 28, 32};
  for (const double h : {0.0000025, 0.000005, 0.00001, 0.00002, 0.00005, 0.0001, 0.0002, 0.0005,
                         0.001, 0.002, 0.005, 0.01, 0.02}) {
    const std::vector<Row> rows = study(h, sweep_counts);
    int first_1 = 0, first_01 = 0;
    for (const int count : sweep_counts) {
      double worst = 0.0;
      for (const Row& r : rows)
        if (r.count == count) worst = std::max(worst, r.error.energy_error);
      if (!first_1 && worst < 1e-2) first_1 = count;
      if (!first_01 && worst < 1e-3) first_01 = count;
    }
    std::printf("csv_sweep,%g,%.0f,%d,%d,%d\n", h, 0.5 / h, first_1, first_01,
                default_control_points(belt(h, 0)));
  }
  return 0;
}
