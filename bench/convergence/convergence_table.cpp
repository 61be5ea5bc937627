// Convergence study (docs/mechanics.md): for the spring-steel belt and the study grasps, the
// Bézier equilibrium at each control-point count against the exact elastica (the ground truth)
// and, beside it, against the high-resolution reference model; and the reference itself against
// the exact elastica. Prints CSV rows (prefixes "csv_truth,", "csv,"), then a human table, then
// the thickness sweep behind default_control_points() (prefix "csv_sweep,"). Energy errors are
// signed (U - U_truth) / U_truth. Not a timing benchmark: run it as a plain program.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fprm/mechanics/control_point_choice.hpp"
#include "fprm/validation/convergence_study.hpp"

namespace {

using namespace fprm;

struct Row {
  std::string grasp;
  int count;
  StudyPoint point;
};

struct Study {
  std::vector<StudyTruths> truths;  // one per study grasp
  std::vector<Row> rows;
};

fprm::Plate belt(double thickness, int control_points) {
  return Plate{0.5, 0.06, thickness, *material_preset("spring_steel"), control_points};
}

Study study(double thickness, const std::vector<int>& counts) {
  Study out;
  for (const StudyGrasp& g : study_grasps()) {
    const StudyTruths& truths = out.truths.emplace_back(study_truths(belt(thickness, 5), g.grasp));
    if (!truths.same_branch)
      std::printf(
          "WARNING: h = %g m, %s: the exact elastica is not the reference's equilibrium "
          "(converged %d, stable %d, self-crossing %d, shape gap %.2e L)\n",
          thickness, g.name.c_str(), truths.exact.converged, truths.exact.stable,
          truths.exact.self_crossing, truths.reference_error.shape_error);
    for (const int count : counts)
      out.rows.push_back({g.name, count, study_point(belt(thickness, count), g.grasp, truths)});
  }
  return out;
}

void print_truths(double h, const Study& s) {
  const std::vector<StudyGrasp> grasps = study_grasps();
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const StudyTruths& t = s.truths[i];
    std::printf("csv_truth,%g,%s,%.8g,%.8g,%+.3e,%.3e,%+.3e,%.3e,%d,%d\n", h,
                grasps[i].name.c_str(), t.exact.energy, t.reference.energy.total(),
                t.reference_error.energy_error, t.reference_error.shape_error,
                t.reference_error.curvature_error, stretching_share(t.reference.energy),
                t.reference.converged && t.reference.stable, t.same_branch);
  }
}

void print_rows(double h, const Study& s) {
  for (const Row& r : s.rows) {
    const StudyPoint& p = r.point;
    std::printf("csv,%g,%s,%d,%.6g,%+.3e,%.3e,%+.3e,%+.3e,%.3e,%+.3e,%.3e,%.3e,%.4g,%d,%d\n", h,
                r.grasp.c_str(), r.count, p.bezier.midline.energy, p.against_exact.energy_error,
                p.against_exact.shape_error, p.against_exact.curvature_error,
                p.against_reference.energy_error, p.against_reference.shape_error,
                p.against_reference.curvature_error, p.bezier.stretching_share, p.bezier.max_strain,
                p.bezier.midline.max_curvature, p.equilibrium.converged, p.equilibrium.stable);
  }
}

void print_table(double h, const Study& s) {
  std::printf("\nh = %g mm (L/h = %.0f); errors against the exact elastica, then the reference\n",
              h * 1e3, 0.5 / h);
  std::printf("%-10s %4s %11s %10s %9s %8s %10s %9s %7s %9s\n", "grasp", "n+1", "U (J)", "dU/U",
              "shape/L", "chi err", "dU/U_ref", "shape/L", "stretch", "max eps");
  for (const Row& r : s.rows) {
    const StudyPoint& p = r.point;
    std::printf("%-10s %4d %11.5g %+10.2e %9.2e %+7.1f%% %+10.2e %9.2e %7.3f %9.2e\n",
                r.grasp.c_str(), r.count, p.bezier.midline.energy, p.against_exact.energy_error,
                p.against_exact.shape_error, 100 * p.against_exact.curvature_error,
                p.against_reference.energy_error, p.against_reference.shape_error,
                p.bezier.stretching_share, p.bezier.max_strain);
  }
}

// The smallest count whose energy error (against the truth `error` picks) is below `bound` on
// every study grasp; 0 if none of `counts` is.
template <typename Error>
int smallest_count(const Study& s, const std::vector<int>& counts, double bound, Error error) {
  for (const int count : counts) {
    double worst = 0.0;
    for (const Row& r : s.rows)
      if (r.count == count) worst = std::max(worst, std::abs(error(r.point).energy_error));
    if (worst < bound) return count;
  }
  return 0;
}

void sweep() {
  std::printf(
      "\nThickness sweep: smallest count whose energy error is below the bound on every study "
      "grasp (0: none up to 32), against the exact elastica and against the reference; the "
      "reference's own largest error against the exact elastica and its largest stretching "
      "share\n");
  std::printf(
      "csv_sweep,thickness_m,length_over_thickness,exact_count_1pct,exact_count_0.1pct,"
      "reference_count_1pct,reference_count_0.1pct,reference_vs_exact_energy_error,"
      "reference_vs_exact_shape_error_over_L,reference_stretching_share,default_control_points\n");
  const std::vector<int> counts = {8, 10, 12, 14, 16, 18, 20, 24, 28, 32};
  const auto exact = [](const StudyPoint& p) { return p.against_exact; };
  const auto reference = [](const StudyPoint& p) { return p.against_reference; };
  for (const double h : {0.0000025, 0.000005, 0.00001, 0.00002, 0.00005, 0.0001, 0.0002, 0.0005,
                         0.001, 0.002, 0.005, 0.01, 0.02}) {
    const Study s = study(h, counts);
    double energy_gap = 0.0, shape_gap = 0.0, stretching = 0.0;
    for (const StudyTruths& t : s.truths) {
      if (std::abs(t.reference_error.energy_error) > std::abs(energy_gap))
        energy_gap = t.reference_error.energy_error;
      shape_gap = std::max(shape_gap, t.reference_error.shape_error);
      stretching = std::max(stretching, stretching_share(t.reference.energy));
    }
    std::printf("csv_sweep,%g,%.0f,%d,%d,%d,%d,%+.2e,%.2e,%.2e,%d\n", h, 0.5 / h,
                smallest_count(s, counts, 1e-2, exact), smallest_count(s, counts, 1e-3, exact),
                smallest_count(s, counts, 1e-2, reference),
                smallest_count(s, counts, 1e-3, reference), energy_gap, shape_gap, stretching,
                default_control_points(belt(h, 0)));
  }
}

}  // namespace

int main() {
  const std::vector<int> counts = {5, 6, 8, 10, 12, 16, 20, 24, 32, 40, 50};
  const std::vector<double> thicknesses = {0.0005, 0.005};
  std::vector<Study> studies;
  for (const double h : thicknesses) studies.push_back(study(h, counts));
  std::printf(
      "csv_truth,thickness_m,grasp,exact_energy_J,reference_energy_J,"
      "reference_vs_exact_energy_error,reference_vs_exact_shape_error_over_L,"
      "reference_vs_exact_curvature_error,reference_stretching_share,reference_converged_stable,"
      "same_branch\n");
  for (std::size_t i = 0; i < thicknesses.size(); ++i) print_truths(thicknesses[i], studies[i]);
  std::printf(
      "csv,thickness_m,grasp,control_points,energy_J,energy_error,shape_error_over_L,"
      "curvature_error,energy_error_vs_reference,shape_error_vs_reference_over_L,"
      "curvature_error_vs_reference,stretching_share,max_strain,max_curvature,converged,stable\n");
  for (std::size_t i = 0; i < thicknesses.size(); ++i) print_rows(thicknesses[i], studies[i]);
  for (std::size_t i = 0; i < thicknesses.size(); ++i) print_table(thicknesses[i], studies[i]);
  sweep();
  return 0;
}
