#include "fprm/mechanics/control_point_choice.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "fprm/validation/convergence_study.hpp"

namespace fprm {
namespace {

Plate belt(double thickness) {
  return Plate{0.5, 0.06, thickness, *material_preset("spring_steel"), 0};
}

TEST(DefaultControlPoints, GrowsWithSlendernessAndNeverLocks) {
  EXPECT_EQ(default_control_points(belt(0.005)), 14);
  EXPECT_EQ(default_control_points(belt(0.0005)), 16);
  EXPECT_EQ(default_control_points(belt(0.00001)), 18);
  EXPECT_EQ(default_control_points(belt(0.000001)), 18);
  int previous = 0;
  for (double h = 0.05; h > 1e-6; h /= 1.5) {
    const int count = default_control_points(belt(h));
    EXPECT_GE(count, previous) << h;
    EXPECT_GT(count, 10) << h;  // never the paper's locking counts
    previous = count;
  }
}

TEST(DefaultControlPoints, KeepsTheEnergyErrorAgainstTheElasticaBelowOnePercent) {
  for (const double h : {0.0002, 0.0005, 0.005}) {
    Plate plate = belt(h);
    plate.control_points = default_control_points(plate);
    for (const StudyGrasp& g : study_grasps()) {
      const StudyPoint point = study_point(plate, g.grasp, study_truths(plate, g.grasp));
      EXPECT_LT(std::abs(point.against_exact.energy_error), 1e-2) << "h " << h << " " << g.name;
      EXPECT_LT(point.bezier.stretching_share, 1e-2) << "h " << h << " " << g.name;
    }
  }
}

}  // namespace
}  // namespace fprm
