// The convergence study (docs/mechanics.md) as assertions: the Bézier model approaches the
// high-resolution reference as control points grow, and locks at the paper's 8 and 10 points on
// a thin plate, much less on a thick one. The full table is printed by bench/convergence.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "fprm/validation/convergence_study.hpp"

namespace fprm {
namespace {

Plate belt(double thickness, int control_points) {
  return Plate{0.5, 0.06, thickness, *material_preset("spring_steel"), control_points};
}

// errors[grasp name][control points] for one thickness.
using Table = std::map<std::string, std::map<int, ReferenceComparison>>;

Table study(double thickness) {
  Table table;
  for (const StudyGrasp& g : study_grasps()) {
    const ReferenceSolution reference = solve_reference(belt(thickness, 5), g.grasp);
    EXPECT_TRUE(reference.converged && reference.stable) << g.name;
    for (const int count : {8, 10, 16, 24}) {
      const StudyPoint point = study_point(belt(thickness, count), g.grasp, reference);
      EXPECT_TRUE(point.equilibrium.converged) << g.name << " " << count;
      // Above ~20 points the Bernstein basis makes the Hessian's condition number exceed the
      // solver's 1e12 eigenvalue floor on a thin plate, so `stable` is only asserted below.
      if (count <= 16) {
        EXPECT_TRUE(point.equilibrium.stable) << g.name << " " << count;
      }
      table[g.name][count] = point.error;
      std::printf("h %.4g %-10s n+1 %2d  dU/U %.2e  shape/L %.2e  stretch %.3f  eps %.2e\n",
                  thickness, g.name.c_str(), count, point.error.energy_error,
                  point.error.shape_error, point.error.stretching_share, point.error.max_strain);
    }
  }
  return table;
}

const Table& thin() {
  static const Table table = study(0.0005);
  return table;
}

const Table& thick() {
  static const Table table = study(0.005);
  return table;
}

TEST(ReferenceComparison, StraightPlateMatchesAndUnevenSpeedIsSeenAsStretchNotShape) {
  const Plate plate = belt(0.0005, 8);
  const Grasp straight{plate.length, 0.0, 0.0};
  const ReferenceSolution reference = solve_reference(plate, straight);
  ASSERT_TRUE(reference.converged);
  EXPECT_LT(reference.energy.total(), 1e-15);  // roundoff only
  // Evenly spaced control points: the undeformed plate, identical to the reference.
  ControlPoints even = ControlPoints::Zero(2, 8);
  even.row(0) = Eigen::RowVectorXd::LinSpaced(8, 0.0, plate.length);
  const ReferenceComparison same = compare_with_reference(plate, even, reference);
  EXPECT_LT(same.shape_error, 1e-12);
  EXPECT_LT(same.energy_error, 1e-6);  // relative to the 1e-12 B/L floor
  // Moving the middle points along the line changes the speed, not the shape: compared at equal
  // arc length the midlines coincide, and all the energy is stretching.
  ControlPoints uneven = even;
  uneven(0, 3) += 0.02;
  uneven(0, 4) += 0.02;
  const ReferenceComparison slid = compare_with_reference(plate, uneven, reference);
  EXPECT_LT(slid.shape_error, 1e-9);
  EXPECT_GT(slid.max_strain, 0.01);
  EXPECT_DOUBLE_EQ(slid.stretching_share, 1.0);
  EXPECT_EQ(slid.max_curvature, 0.0);
}

TEST(Convergence, ThinPlateConvergesFrom16ControlPoints) {
  for (const auto& [name, row] : thin()) {
    EXPECT_LT(row.at(16).energy_error, 1e-3) << name;
    EXPECT_LT(row.at(16).shape_error, 1e-3) << name;
    EXPECT_LT(row.at(24).energy_error, 1e-4) << name;  // the reference's own error is ~2e-5
    EXPECT_LT(row.at(24).shape_error, 1e-5) << name;
    EXPECT_LT(std::abs(row.at(24).curvature_overshoot), 0.01) << name;
  }
}

TEST(Convergence, ThinPlateLocksAtThePapersCounts) {
  for (const char* name : {"bent", "shortened", "u_turn"}) {
    const auto& row = thin().at(name);
    // 8 points: the energy is off by tens of percent to 17x, mostly stretching, with a residual
    // membrane strain near the yield strain 6e-3 instead of the reference's ~1e-5.
    EXPECT_GT(row.at(8).energy_error, 0.3) << name;
    EXPECT_GT(row.at(8).stretching_share, 0.25) << name;
    EXPECT_GT(row.at(8).max_strain, 1e-3) << name;
    EXPECT_GT(row.at(8).shape_error, 5e-3) << name;
    // 10 points: still several percent off, and the curvature is far from the reference's.
    EXPECT_GT(row.at(10).energy_error, 0.02) << name;
    EXPECT_GT(std::abs(row.at(10).curvature_overshoot), 0.05) << name;
    // Errors fall with the count.
    EXPECT_GT(row.at(8).energy_error, row.at(10).energy_error) << name;
    EXPECT_GT(row.at(10).energy_error, row.at(16).energy_error) << name;
    EXPECT_GT(row.at(10).shape_error, row.at(16).shape_error) << name;
    EXPECT_GT(row.at(16).shape_error, row.at(24).shape_error) << name;
  }
  // The worst case reaches the 5.7e-3 strain of the independent check.
  EXPECT_GT(thin().at("bent").at(8).max_strain, 5e-3);
}

TEST(Convergence, PureArcsAreFineAtAnyCount) {
  for (const auto& [count, error] : thin().at("arc")) {
    EXPECT_LT(error.energy_error, 1e-5) << count;
    EXPECT_LT(error.shape_error, 1e-4) << count;
  }
}

TEST(Convergence, LockingIsMuchWeakerOnAThickPlate) {
  // Ten times thicker: the stretching penalty relative to bending falls by (L/h)^2 = 100x.
  for (const char* name : {"bent", "shortened", "u_turn"}) {
    const auto& a = thin().at(name).at(8);
    const auto& b = thick().at(name).at(8);
    EXPECT_GT(a.energy_error, 10 * b.energy_error) << name;
    EXPECT_GT(a.stretching_share, 5 * b.stretching_share) << name;
    EXPECT_LT(thick().at(name).at(16).energy_error, 1e-3) << name;
  }
}

}  // namespace
}  // namespace fprm
