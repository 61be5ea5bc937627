#include "fprm/mechanics/elastic_limits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace fprm {
namespace {

Plate belt(int control_points) {
  return Plate{0.5, 0.06, 0.0005, *material_preset("spring_steel"), control_points};
}

Grasp arc_grasp(double length, double k) {
  return {std::sin(k * length) / k, (1.0 - std::cos(k * length)) / k, k * length};
}

TEST(ElasticLimits, TightArcBeyondTheCurvatureLimitIsRejectedNamingCurvature) {
  // A half-turn arc at 1.3x the limit 2 eps_max / h = 24 1/m, on a plate short enough
  // (L = 0.1 m, kL = 3.1) that 16 control points trace it to 1e-6.
  Plate short_plate = belt(16);
  short_plate.length = 0.1;
  const double limit = short_plate.curvature_limit();
  const double k = 1.3 * limit;
  const EquilibriumSolver short_solver(short_plate);
  const Grasp grasp = arc_grasp(short_plate.length, k);
  const Equilibrium e = short_solver.solve(grasp);
  ASSERT_TRUE(e.converged && e.stable);
  const ElasticCheck check = check_elastic_limits(short_plate, grasp, e.control_points);
  EXPECT_TRUE(check.reachable);
  EXPECT_FALSE(check.admissible);
  EXPECT_NEAR(check.max_curvature, k, 1e-3 * k);
  EXPECT_NEAR(check.curvature_limit, 24.0, 1e-12);
  EXPECT_NE(check.reason.find("curvature"), std::string::npos) << check.reason;
  EXPECT_EQ(check.reason.find("strain"), std::string::npos) << check.reason;
}

TEST(ElasticLimits, UnreachableGraspStillSolvesButIsRejected) {
  const Plate plate = belt(10);
  const EquilibriumSolver solver(plate);
  const Grasp grasp{0.52, 0.0, 0.0};  // 4 % beyond the length: forced stretching
  const Equilibrium e = solver.solve(grasp);
  EXPECT_TRUE(e.converged);
  const ElasticCheck check = check_elastic_limits(plate, grasp, e.control_points);
  EXPECT_FALSE(check.reachable);
  EXPECT_FALSE(check.admissible);
  EXPECT_NE(check.reason.find("apart"), std::string::npos) << check.reason;
  EXPECT_NE(check.reason.find("strain"), std::string::npos) << check.reason;
  // The curve is at least as long as its chord, 1.04 L, so the largest strain is >= 0.04.
  EXPECT_GE(check.max_strain, 0.04);
  EXPECT_LT(check.max_strain, 0.06);
  EXPECT_FALSE(locking_suspected(plate, e));  // stretching is physical here, not locking
}

TEST(ElasticLimits, MildGraspIsAdmissibleWithTheArcCurvature) {
  const Plate plate = belt(16);
  const EquilibriumSolver solver(plate);
  const double k = 2.0;  // 1/m, well below the 24 1/m limit
  const Grasp grasp = arc_grasp(plate.length, k);
  const Equilibrium e = solver.solve(grasp);
  const ElasticCheck check = check_elastic_limits(plate, grasp, e.control_points);
  EXPECT_TRUE(check.admissible) << check.reason;
  EXPECT_TRUE(check.reason.empty());
  EXPECT_NEAR(check.max_curvature, k, 1e-4 * k);
  EXPECT_LT(check.max_strain, 1e-5);
}

TEST(ElasticLimits, StraightPlateHasNoStrainNoCurvature) {
  const Plate plate = belt(8);
  ControlPoints p(2, 8);
  for (int i = 0; i < 8; ++i) p.col(i) << i * plate.length / 7, 0.0;
  const ElasticCheck check = check_elastic_limits(plate, Grasp{plate.length, 0.0, 0.0}, p);
  EXPECT_TRUE(check.admissible);
  EXPECT_LT(check.max_strain, 1e-15);
  EXPECT_EQ(check.max_curvature, 0.0);
}

// The exact elastica's check: no strain, the arc's own curvature (no force, so the bound between
// nodes adds nothing), rejected beyond the limit as the Bézier check is.
TEST(ElasticaLimits, ArcHasItsCurvatureAndNoStrain) {
  Plate short_plate = belt(16);
  short_plate.length = 0.1;
  const ElasticaSolver solver(short_plate);
  for (const double factor : {0.5, 1.3}) {
    const double k = factor * short_plate.curvature_limit();
    const ElasticaSolution e = solver.solve(arc_grasp(short_plate.length, k));
    ASSERT_TRUE(e.converged && e.stable);
    const ElasticCheck check = check_elastica_limits(short_plate, e);
    EXPECT_EQ(check.max_strain, 0.0);
    EXPECT_NEAR(check.max_curvature, k, 1e-6 * k);
    EXPECT_EQ(check.admissible, factor < 1.0) << check.reason;
    if (factor > 1.0) {
      EXPECT_NE(check.reason.find("curvature"), std::string::npos);
    }
  }
}

// Where the curvature varies, the bound covers the curve between the nodes: it is at least the
// largest |theta'| of the equilibrium traced 16 times finer.
TEST(ElasticaLimits, CurvatureBoundCoversTheCurveBetweenNodes) {
  const Plate plate = belt(16);
  const ElasticaSolution e = ElasticaSolver(plate).solve(Grasp{0.2, 0.05, 1.0});
  ASSERT_TRUE(e.converged && e.stable);
  ElasticaOptions fine;
  fine.steps = 16 * ElasticaOptions{}.steps;
  const double exact = ElasticaSolver(plate, fine).integrate(e.curvature[0], e.force).max_curvature;
  const ElasticCheck check = check_elastica_limits(plate, e);
  EXPECT_GE(check.max_curvature, exact);
  EXPECT_LE(check.max_curvature, exact * (1.0 + 1e-2));
  EXPECT_FALSE(check.self_contact);
}

// Below x1 ~ 0.14 L the clamped buckle's lobes pass through each other: self-contact.
TEST(ElasticaLimits, SelfCrossingBuckleIsSelfContact) {
  Plate plate = belt(16);
  plate.thickness = 1e-4;  // a thin foil, so that the tight lobes stay within the curvature limit
  bool found = false;
  for (const ElasticaSolution& e : ElasticaSolver(plate).equilibria(Grasp{0.05, 0.0, 0.0})) {
    if (!e.self_crossing) continue;
    found = true;
    const ElasticCheck check = check_elastica_limits(plate, e);
    EXPECT_TRUE(check.self_contact);
    EXPECT_FALSE(check.admissible);
    EXPECT_NE(check.reason.find("self-contact"), std::string::npos) << check.reason;
  }
  EXPECT_TRUE(found);
}

TEST(Locking, IndicatorSeparatesLockedFromConvergedCounts) {
  for (const Grasp& grasp :
       {Grasp{0.4, 0.05, 0.5}, Grasp{0.45, 0.0, 0.0}, Grasp{0.15, 0.16, std::numbers::pi}}) {
    for (const int count : {8, 10}) {
      const Plate plate = belt(count);
      EXPECT_TRUE(locking_suspected(plate, EquilibriumSolver(plate).solve(grasp))) << count;
    }
    for (const int count : {16, 24}) {
      const Plate plate = belt(count);
      EXPECT_FALSE(locking_suspected(plate, EquilibriumSolver(plate).solve(grasp))) << count;
    }
  }
}

TEST(Locking, ThickPlateConvergedShapeIsNotFlagged) {
  // h = 10 mm on L = 0.5 m: a converged 24-point shape keeps a physical stretching share of
  // ~9 (h/L)^2 = 3.6e-3, above the thin-plate threshold 1e-3 but below 50 (h/L)^2 = 0.02.
  Plate plate = belt(24);
  plate.thickness = 0.01;
  EXPECT_NEAR(locking_threshold(plate), 0.02, 1e-15);
  EXPECT_DOUBLE_EQ(locking_threshold(belt(8)), kLockingStretchingShare);
  const EquilibriumSolver solver(plate);
  for (const Grasp& grasp :
       {Grasp{0.4, 0.05, 0.5}, Grasp{0.45, 0.0, 0.0}, Grasp{0.15, 0.16, std::numbers::pi}}) {
    const Equilibrium e = solver.solve(grasp);
    ASSERT_TRUE(e.converged && e.stable);
    EXPECT_GT(stretching_share(e.energy), 1e-4);  // physical stretching, not roundoff
    EXPECT_FALSE(locking_suspected(plate, e)) << stretching_share(e.energy);
  }
}

}  // namespace
}  // namespace fprm
