// The convergence study (docs/mechanics.md) as assertions: the Bézier model approaches the
// exact elastica as control points grow, down to the extensibility the elastica leaves out, and
// locks at the paper's 8 and 10 points on a thin plate, much less on a thick one. The full table
// is printed by bench/convergence.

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

// rows[grasp name][control points] for one thickness.
using Table = std::map<std::string, std::map<int, StudyPoint>>;

Table study(double thickness) {
  Table table;
  for (const StudyGrasp& g : study_grasps()) {
    const StudyTruths truths = study_truths(belt(thickness, 5), g.grasp);
    EXPECT_TRUE(truths.reference.converged && truths.reference.stable) << g.name;
    EXPECT_TRUE(truths.same_branch) << g.name;
    for (const int count : {8, 10, 16, 24}) {
      const StudyPoint point = study_point(belt(thickness, count), g.grasp, truths);
      EXPECT_TRUE(point.equilibrium.converged) << g.name << " " << count;
      // Above ~20 points the Bernstein basis makes the Hessian's condition number exceed the
      // solver's 1e12 eigenvalue floor on a thin plate, so `stable` is only asserted below.
      if (count <= 16) {
        EXPECT_TRUE(point.equilibrium.stable) << g.name << " " << count;
      }
      std::printf("h %.4g %-10s n+1 %2d  dU/U %+.2e  shape/L %.2e  stretch %.2e  eps %.2e\n",
                  thickness, g.name.c_str(), count, point.against_exact.energy_error,
                  point.against_exact.shape_error, point.bezier.stretching_share,
                  point.bezier.max_strain);
      table[g.name][count] = point;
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

TEST(BezierMeasures, StraightPlateMatchesAndUnevenSpeedIsSeenAsStretchNotShape) {
  const Plate plate = belt(0.0005, 8);
  const Grasp straight{plate.length, 0.0, 0.0};
  const ReferenceSolution reference = solve_reference(plate, straight);
  ASSERT_TRUE(reference.converged);
  EXPECT_LT(reference.energy.total(), 1e-15);  // roundoff only
  // Evenly spaced control points: the undeformed plate, identical to the reference.
  ControlPoints even = ControlPoints::Zero(2, 8);
  even.row(0) = Eigen::RowVectorXd::LinSpaced(8, 0.0, plate.length);
  const MidlineGap same =
      midline_gap(plate, measure_bezier(plate, even).midline, summary_of(reference));
  EXPECT_LT(same.shape_error, 1e-12);
  EXPECT_LT(std::abs(same.energy_error), 1e-6);  // relative to the 1e-12 B/L floor
  // Moving the middle points along the line changes the speed, not the shape: compared at equal
  // arc length the midlines coincide, and all the energy is stretching.
  ControlPoints uneven = even;
  uneven(0, 3) += 0.02;
  uneven(0, 4) += 0.02;
  const BezierMeasures slid = measure_bezier(plate, uneven);
  EXPECT_LT(midline_gap(plate, slid.midline, summary_of(reference)).shape_error, 1e-9);
  EXPECT_GT(slid.max_strain, 0.01);
  EXPECT_DOUBLE_EQ(slid.stretching_share, 1.0);
  EXPECT_EQ(slid.midline.max_curvature, 0.0);
}

TEST(Convergence, ThinPlateConvergesFrom16ControlPoints) {
  for (const auto& [name, row] : thin()) {
    EXPECT_LT(std::abs(row.at(16).against_exact.energy_error), 1e-3) << name;
    EXPECT_LT(row.at(16).against_exact.shape_error, 1e-3) << name;
    EXPECT_LT(std::abs(row.at(24).against_exact.energy_error), 2e-5) << name;
    EXPECT_LT(row.at(24).against_exact.shape_error, 5e-6) << name;
    EXPECT_LT(std::abs(row.at(24).against_exact.curvature_error), 0.01) << name;
  }
}

TEST(Convergence, ArcsAreExactAgainstTheElastica) {
  // A Bézier curve follows a circle closely at constant speed: from 16 points the arc is within
  // 5e-7 L of the exact one, finer than the reference's own ~1e-6 L.
  for (const int count : {16, 24}) {
    const StudyPoint& point = thin().at("arc").at(count);
    EXPECT_LT(point.against_exact.shape_error, 5e-7) << count;
    EXPECT_LT(std::abs(point.against_exact.energy_error), 1e-6) << count;
    EXPECT_LT(std::abs(point.against_exact.curvature_error), 1e-4) << count;
  }
}

TEST(Convergence, ConvergedEnergyIsBelowTheElasticaByItsStretchingEnergy) {
  // The inextensible elastica leaves out the membrane strain: allowing it releases about as much
  // bending energy as it stores in stretching, so the converged Bézier energy sits below the exact
  // one by its stretching share (~9 (h/L)^2), on thin and thick plates alike.
  for (const Table* table : {&thin(), &thick()}) {
    for (const auto& [name, row] : *table) {
      const StudyPoint& point = row.at(24);
      const double share = point.bezier.stretching_share;
      EXPECT_LT(point.against_exact.energy_error, 0.0) << name;
      EXPECT_NEAR(-point.against_exact.energy_error, share, 0.05 * share) << name;
    }
  }
}

TEST(Convergence, ThinPlateLocksAtThePapersCounts) {
  for (const char* name : {"bent", "shortened", "u_turn"}) {
    const auto& row = thin().at(name);
    // 8 points: the energy is off by tens of percent to 17x, mostly stretching, with a residual
    // membrane strain near the yield strain 6e-3 instead of the exact ~1e-5.
    EXPECT_GT(row.at(8).against_exact.energy_error, 0.3) << name;
    EXPECT_GT(row.at(8).bezier.stretching_share, 0.25) << name;
    EXPECT_GT(row.at(8).bezier.max_strain, 1e-3) << name;
    EXPECT_GT(row.at(8).against_exact.shape_error, 5e-3) << name;
    // 10 points: still several percent off, and the curvature is far from the exact one.
    EXPECT_GT(row.at(10).against_exact.energy_error, 0.02) << name;
    EXPECT_GT(std::abs(row.at(10).against_exact.curvature_error), 0.05) << name;
    // Errors fall with the count.
    EXPECT_GT(row.at(8).against_exact.energy_error, row.at(10).against_exact.energy_error) << name;
    EXPECT_GT(row.at(10).against_exact.energy_error,
              std::abs(row.at(16).against_exact.energy_error))
        << name;
    EXPECT_GT(row.at(10).against_exact.shape_error, row.at(16).against_exact.shape_error) << name;
    EXPECT_GT(row.at(16).against_exact.shape_error, row.at(24).against_exact.shape_error) << name;
  }
  // The worst case reaches the 5.7e-3 strain of the independent check.
  EXPECT_GT(thin().at("bent").at(8).bezier.max_strain, 5e-3);
}

TEST(Convergence, LockingIsMuchWeakerOnAThickPlate) {
  // Ten times thicker: the stretching penalty relative to bending falls by (L/h)^2 = 100x. The
  // errors are taken against the reference, the extensible model the Bézier one discretises: the
  // elastica's own 1e-4..1e-3 gap from it at L/h = 100 is no error of the discretisation.
  for (const char* name : {"bent", "shortened", "u_turn"}) {
    const StudyPoint& a = thin().at(name).at(8);
    const StudyPoint& b = thick().at(name).at(8);
    EXPECT_GT(a.against_reference.energy_error, 10 * b.against_reference.energy_error) << name;
    EXPECT_GT(a.bezier.stretching_share, 5 * b.bezier.stretching_share) << name;
    EXPECT_LT(std::abs(thick().at(name).at(16).against_reference.energy_error), 1e-3) << name;
  }
}

}  // namespace
}  // namespace fprm
