#include "fprm/mechanics/equilibrium.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <thread>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

constexpr double kPi = std::numbers::pi;

Plate belt(int control_points) {
  return Plate{0.5, 0.06, 0.0005, *material_preset("spring_steel"), control_points};
}

double midpoint_height(const Equilibrium& e) {
  return BezierCurve(e.control_points).evaluate(0.5).y();
}

// The grasp that puts the free end on the circular arc of curvature k through the origin,
// tangent to x1 there: end (sin kL / k, (1 - cos kL) / k), theta = kL.
Grasp arc_grasp(double length, double k) {
  return {std::sin(k * length) / k, (1.0 - std::cos(k * length)) / k, k * length};
}

// Largest distance of the midline from that circle (centre (0, 1/k), radius 1/k), over 401
// samples.
double distance_to_arc(const Equilibrium& e, double k) {
  const Eigen::Matrix2Xd curve = BezierCurve(e.control_points).sample(401);
  double worst = 0.0;
  for (int j = 0; j < curve.cols(); ++j)
    worst =
        std::max(worst, std::abs((curve.col(j) - Eigen::Vector2d(0.0, 1.0 / k)).norm() - 1.0 / k));
  return worst;
}

struct ArcCase {
  int control_points;
  double shape_tolerance;   // max distance to the circle / L
  double energy_tolerance;  // |U_bending - B k^2 L / 2| / (B k^2 L / 2)
};

// No polynomial traces a circle at constant speed, so the optimum trades a little stretching
// (~1e-6 J) against bending: beyond 10 points the residual sits at ~1e-6 relative in energy and
// ~5e-7 L in shape for any count (measured; it is set by that trade and the quadrature, not by
// the degree). At 8 points the degree itself limits the shape at kL = 3 (4.9e-5 L measured).
// Tolerances are ~3x the worst measured value over kL = 0.5, 1.5, 3.
class Arcs : public ::testing::TestWithParam<ArcCase> {};

TEST_P(Arcs, GraspOnAnArcGivesThatArcWithItsBendingEnergy) {
  const ArcCase c = GetParam();
  const Plate plate = belt(c.control_points);
  const EquilibriumSolver solver(plate);
  const double bending = plate.bending_stiffness();
  for (const double turning : {0.5, 1.5, 3.0}) {
    const double k = turning / plate.length;
    const Equilibrium e = solver.solve(arc_grasp(plate.length, k));
    EXPECT_TRUE(e.converged && e.stable) << "kL " << turning;
    const double shape = distance_to_arc(e, k) / plate.length;
    const double expected = 0.5 * bending * k * k * plate.length;
    const double energy = std::abs(e.energy.bending - expected) / expected;
    std::printf("arc n+1=%d kL=%.1f: distance/L %.2e, bending energy error %.2e, stretch %.2e J\n",
                c.control_points, turning, shape, energy, e.energy.stretching);
    EXPECT_LT(shape, c.shape_tolerance) << "kL " << turning;
    EXPECT_LT(energy, c.energy_tolerance) << "kL " << turning;
  }
}

INSTANTIATE_TEST_SUITE_P(Counts, Arcs,
                         ::testing::Values(ArcCase{8, 1.5e-4, 2e-6}, ArcCase{10, 2e-6, 5e-6},
                                           ArcCase{16, 2e-6, 5e-6}, ArcCase{24, 2e-6, 5e-6}));

TEST(EulerBuckling, EndShorteningBucklesUpStablyWithTheClampedEulerLoad) {
  const Plate plate = belt(16);
  const EquilibriumSolver solver(plate);
  const double euler = 4.0 * kPi * kPi * plate.bending_stiffness() / (plate.length * plate.length);
  double previous_error = 1.0;
  for (const double delta : {1e-2, 3e-3, 1e-3}) {
    const Equilibrium e = solver.solve(Grasp{plate.length * (1.0 - delta), 0.0, 0.0});
    EXPECT_TRUE(e.converged);
    EXPECT_TRUE(e.stable);
    EXPECT_GT(e.min_hessian_eigenvalue, 0.0);
    // Buckled towards +x3 (the documented sign), with the clamped–clamped amplitude
    // 2 L sqrt(delta) / pi of the small-deflection mode 1 - cos(2 pi x / L), within 10 %.
    const double amplitude = 2.0 * plate.length * std::sqrt(delta) / kPi;
    EXPECT_NEAR(midpoint_height(e), amplitude, 0.1 * amplitude) << "delta " << delta;
    const double force = -solver.grasp_gradient(e).x();
    const double error = std::abs(force / euler - 1.0);
    std::printf("buckling delta=%.0e: end force %.4f N, 4 pi^2 B / L^2 = %.4f N, error %.2e\n",
                delta, force, euler, error);
    EXPECT_LT(error, previous_error) << "the end force must tend to the Euler load";
    previous_error = error;
  }
  EXPECT_LT(previous_error, 0.02);
}

TEST(EulerBuckling, TenPercentShorteningBucklesUpFromTheStraightSaddle) {
  for (const int count : {8, 10, 16}) {
    const EquilibriumSolver solver(belt(count));
    const Equilibrium e = solver.solve(Grasp{0.45, 0.0, 0.0});
    EXPECT_TRUE(e.converged && e.stable) << count;
    EXPECT_GT(midpoint_height(e), 0.05) << count;
  }
}

TEST(WarmStart, StaysOnTheBranchOfTheStartInFewIterations) {
  const EquilibriumSolver solver(belt(16));
  const Equilibrium up = solver.solve(Grasp{0.45, 0.0, 0.0});
  ControlPoints down_points = up.control_points;
  down_points.row(1) *= -1.0;  // the mirror image: the same energy, buckled down
  const Equilibrium down = solver.solve(Grasp{0.45, 0.0, 0.0}, down_points);
  ASSERT_TRUE(down.converged && down.stable);
  EXPECT_LT(midpoint_height(down), -0.05);
  EXPECT_NEAR(down.energy.total(), up.energy.total(), 1e-9 * up.energy.total());

  const Grasp stepped{0.449, 0.0, 0.01};  // the local planner's step: 1 mm, 0.01 rad
  const Equilibrium next = solver.solve(stepped, down.control_points);
  EXPECT_TRUE(next.converged && next.stable);
  EXPECT_LT(midpoint_height(next), -0.05);
  // Measured (chord steps counted): 16 iterations at 16 points (the kinked start next to the
  // moved edge is indefinite: 3 trust-region steps, then 9 line-searched Newton steps along the
  // stretching valley), and 4 at the paper's 8.
  EXPECT_LE(next.iterations, 20);
  const EquilibriumSolver paper(belt(8));
  const Equilibrium start = paper.solve(Grasp{0.4, 0.05, 0.5});
  const Equilibrium warm = paper.solve(Grasp{0.401, 0.05, 0.51}, start.control_points);
  EXPECT_TRUE(warm.converged && warm.stable);
  EXPECT_LE(warm.iterations, 5);
}

TEST(EquilibriumAccuracy, ReminimizingAConvergedResultMovesNothing) {
  for (const int count : {8, 10, 16}) {
    const Plate plate = belt(count);
    const EquilibriumSolver solver(plate);
    for (const Grasp& grasp : {Grasp{0.4, 0.05, 0.5}, Grasp{0.15, 0.16, kPi}}) {
      const Equilibrium first = solver.solve(grasp);
      ASSERT_TRUE(first.converged && first.stable);
      const Equilibrium again = solver.solve(grasp, first.control_points);
      EXPECT_TRUE(again.converged);
      EXPECT_LT((again.control_points - first.control_points).cwiseAbs().maxCoeff(),
                1e-6 * plate.length)
          << count;
    }
  }
}

// Simpson converges as h^4, but the integrand of a 16-point optimum is a high-degree rational
// function of u and the optimum partly adapts to the nodes (its strain vanishes near them), so
// 64 intervals resolve the energy only to ~2e-5 (measured); the default rule (Gauss–Legendre,
// 48 nodes) agrees with a 1024-interval Simpson evaluation to 1e-7 (measured: <= 1.6e-10).
TEST(EquilibriumAccuracy, AccurateQuadraturesAgreeOnConvergedShapes) {
  const Plate plate = belt(16);
  const EquilibriumSolver solver(plate);
  const ElasticEnergy coarse(plate, 64), fine(plate, 256), finest(plate, 1024);
  for (const Grasp& grasp : {Grasp{0.4, 0.05, 0.5}, Grasp{0.45, 0.0, 0.0}, Grasp{0.15, 0.16, kPi},
                             arc_grasp(0.5, 3.0)}) {
    const Equilibrium e = solver.solve(grasp);
    const double u64 = coarse.parts(e.control_points).total();
    const double u256 = fine.parts(e.control_points).total();
    const double u1024 = finest.parts(e.control_points).total();
    std::printf("quadrature: |U64/U256 - 1| = %.1e, |U_default/U1024 - 1| = %.1e\n",
                std::abs(u64 / u256 - 1.0), std::abs(e.energy.total() / u1024 - 1.0));
    EXPECT_NEAR(u64, u256, 5e-5 * u256);
    EXPECT_NEAR(e.energy.total(), u1024, 2e-7 * u1024);
  }
}

// The Gauss–Legendre default (one rule of 3 (n+1) points) against Simpson with 1024 intervals
// (the accurate quadrature of docs/path-format.md): measured 4.7e-9 L and 8.3e-8 relative energy at
// 8 points, 2.4e-7 L and 1.6e-10 at 16 (mostly Simpson's own error there). Tolerances are ~4x
// those. The composite rule used before was off by 6.5e-7 L / 6e-5 and 3.8e-5 L / 7e-8.
TEST(EquilibriumAccuracy, GaussLegendreFindsTheAccurateQuadraturesMinimum) {
  struct Case {
    int count;
    double shape_tolerance, energy_tolerance;
  };
  for (const Case c : {Case{8, 2e-8, 3e-7}, Case{16, 1e-6, 1e-9}}) {
    const Plate plate = belt(c.count);
    SolveOptions gauss, simpson;
    gauss.quadrature = Quadrature::gauss_legendre;
    simpson.simpson_intervals = 1024;
    const EquilibriumSolver gauss_solver(plate, gauss), reference(plate, simpson);
    EXPECT_EQ(gauss_solver.energy().quadrature_nodes(), 3 * c.count);
    EXPECT_EQ(gauss_solver.energy().simpson_intervals(), 0);
    for (const Grasp& grasp : {Grasp{0.4, 0.05, 0.5}, Grasp{0.45, 0.0, 0.0}, arc_grasp(0.5, 3.0)}) {
      const Equilibrium g = gauss_solver.solve(grasp), r = reference.solve(grasp);
      ASSERT_TRUE(g.converged && g.stable) << c.count;
      EXPECT_LT((g.control_points - r.control_points).cwiseAbs().maxCoeff(),
                c.shape_tolerance * plate.length)
          << c.count;
      EXPECT_NEAR(g.energy.total(), r.energy.total(), c.energy_tolerance * r.energy.total())
          << c.count;
    }
  }
  // An explicit Simpson count still selects Simpson.
  SolveOptions both;
  both.quadrature = Quadrature::gauss_legendre;
  both.simpson_intervals = 100;
  EXPECT_EQ(EquilibriumSolver(belt(8), both).energy().simpson_intervals(), 100);
}

TEST(Solver, NewtonAndConjugateGradientsFindTheSameMinimum) {
  const Plate plate = belt(8);
  const EquilibriumSolver newton(plate);
  SolveOptions options;
  options.method = Minimizer::conjugate_gradient;
  const EquilibriumSolver cg(plate, options);
  for (const Grasp& grasp : {Grasp{0.4, 0.05, 0.5}, Grasp{0.45, 0.0, 0.0}, Grasp{0.15, 0.16, kPi},
                             arc_grasp(0.5, 3.0)}) {
    const Equilibrium a = newton.solve(grasp), b = cg.solve(grasp);
    EXPECT_TRUE(a.converged && a.stable && b.converged && b.stable);
    EXPECT_NEAR(a.energy.total(), b.energy.total(), 1e-8 * a.energy.total());
    EXPECT_LT((a.control_points - b.control_points).cwiseAbs().maxCoeff(), 1e-5 * plate.length);
  }
}

TEST(Solver, GraspGradientMatchesDifferencesOfTheEquilibriumEnergy) {
  const EquilibriumSolver solver(belt(10));
  const Grasp grasp{0.4, 0.05, 0.5};
  const Equilibrium e = solver.solve(grasp);
  const Eigen::Vector3d g = solver.grasp_gradient(e);
  Eigen::Vector3d numeric;
  const double steps[3] = {1e-6, 1e-6, 1e-5};
  for (int axis = 0; axis < 3; ++axis) {
    Grasp plus = grasp, minus = grasp;
    double* p = axis == 0 ? &plus.x1 : axis == 1 ? &plus.x3 : &plus.theta;
    double* m = axis == 0 ? &minus.x1 : axis == 1 ? &minus.x3 : &minus.theta;
    *p += steps[axis];
    *m -= steps[axis];
    numeric[axis] = (solver.solve(plus, e.control_points).energy.total() -
                     solver.solve(minus, e.control_points).energy.total()) /
                    (2.0 * steps[axis]);
  }
  EXPECT_TRUE(test::relatively_near(g, numeric, 1e-5));
}

TEST(Solver, DefaultStartMeetsTheGraspAndColdSolvesOfTypicalGraspsAreStable) {
  const Plate plate = belt(10);
  const EquilibriumSolver solver(plate);
  for (const Grasp& grasp : {Grasp{0.4, 0.05, 0.5}, Grasp{0.45, 0.0, 0.0}, Grasp{0.15, 0.16, kPi},
                             Grasp{0.4, 0.1, 0.0}, Grasp{0.3, 0.2, 2.0}}) {
    const ControlPoints start = solver.default_start(grasp);
    ControlPoints expected = start;
    apply_grasp(plate, grasp, expected);
    EXPECT_TRUE(test::near(start, expected, 1e-15));
    EXPECT_TRUE(test::near(solver.default_start(grasp), start, 0.0));  // deterministic
    const Equilibrium e = solver.solve(grasp);
    EXPECT_TRUE(e.converged && e.stable) << grasp.x1 << " " << grasp.x3 << " " << grasp.theta;
    EXPECT_GT(e.min_hessian_eigenvalue, 0.0);
  }
}

TEST(Solver, ConcurrentSolvesOnOneSolverGiveTheSerialResults) {
  const EquilibriumSolver solver(belt(10));
  const std::vector<Grasp> grasps = {{0.4, 0.05, 0.5}, {0.45, 0.0, 0.0}, {0.15, 0.16, kPi},
                                     {0.3, 0.2, 2.0},  {0.42, 0.1, 0.0}, {0.35, -0.1, -1.0}};
  std::vector<ControlPoints> serial;
  for (const Grasp& g : grasps) serial.push_back(solver.solve(g).control_points);
  std::vector<std::vector<ControlPoints>> parallel(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (const Grasp& g : grasps) parallel[t].push_back(solver.solve(g).control_points);
    });
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < 4; ++t)
    for (std::size_t i = 0; i < grasps.size(); ++i)
      EXPECT_TRUE(test::near(parallel[t][i], serial[i], 0.0)) << "thread " << t << " grasp " << i;
}

// The Cholesky stability test (compute_min_eigenvalue = false) against the eigenvalues: the same
// verdict on stable minima of typical grasps and on a saddle (the straight compressed plate
// after one trust-region step is still unstable), the same shapes.
TEST(Solver, CholeskyStabilityTestAgreesWithTheEigenvalues) {
  for (const int count : {8, 10, 16, 24}) {
    const Plate plate = belt(count);
    SolveOptions cheap;
    cheap.compute_min_eigenvalue = false;
    const EquilibriumSolver with_eigenvalue(plate), without(plate, cheap);
    for (const Grasp& grasp : {Grasp{0.4, 0.05, 0.5}, Grasp{0.45, 0.0, 0.0}, Grasp{0.15, 0.16, kPi},
                               Grasp{0.3, 0.2, 2.0}}) {
      const Equilibrium a = with_eigenvalue.solve(grasp), b = without.solve(grasp);
      EXPECT_TRUE(a.stable && a.min_hessian_eigenvalue > 0.0) << count;
      EXPECT_TRUE(b.stable) << count;
      EXPECT_TRUE(std::isnan(b.min_hessian_eigenvalue));
      EXPECT_TRUE(test::near(a.control_points, b.control_points, 0.0));
    }
    ControlPoints straight(2, count);
    for (int i = 0; i < count; ++i) straight.col(i) << 0.45 * i / (count - 1.0), 0.0;
    SolveOptions one_step, one_cheap_step = cheap;
    one_step.max_iterations = one_cheap_step.max_iterations = 1;
    const Equilibrium a = EquilibriumSolver(plate, one_step).solve({0.45, 0.0, 0.0}, straight);
    const Equilibrium b =
        EquilibriumSolver(plate, one_cheap_step).solve({0.45, 0.0, 0.0}, straight);
    EXPECT_LT(a.min_hessian_eigenvalue, 0.0) << count;
    EXPECT_FALSE(a.stable) << count;
    EXPECT_FALSE(b.stable) << count;
  }
}

TEST(Solver, WarmStartWithTheWrongPointCountIsBadInput) {
  const EquilibriumSolver solver(belt(8));
  EXPECT_THROW(solver.solve(Grasp{0.4, 0.0, 0.0}, ControlPoints::Zero(2, 7)), InputError);
}

// The locking observation, reproduced: minimum energies (J) for 8 / 10 / 16 / 24 control
// points. They match the numbers to their printed digits with the default quadrature.
TEST(Locking, MinimumEnergiesMatchTheIndependentCheck) {
  struct Row {
    Grasp grasp;
    double energies[4];
    double half_units[4];  // half a unit in the last digit the issue prints
  };
  const Row rows[] = {
      {{0.4, 0.05, 0.5}, {26.1, 1.62, 1.484, 1.483}, {0.05, 0.005, 0.0005, 0.0005}},
      {{0.45, 0.0, 0.0}, {4.71, 1.27, 1.106, 1.106}, {0.005, 0.005, 0.0005, 0.0005}},
      {{0.15, 0.16, kPi}, {3.44, 2.34, 2.263, 2.263}, {0.005, 0.005, 0.0005, 0.0005}}};
  const int counts[4] = {8, 10, 16, 24};
  for (const Row& row : rows) {
    for (int c = 0; c < 4; ++c) {
      const Equilibrium e = EquilibriumSolver(belt(counts[c])).solve(row.grasp);
      std::printf(
          "locking n+1=%d grasp (%.2f, %.2f, %.2f): U = %.4f J (issue %.4g), stretching "
          "share %.2e\n",
          counts[c], row.grasp.x1, row.grasp.x3, row.grasp.theta, e.energy.total(), row.energies[c],
          stretching_share(e.energy));
      EXPECT_TRUE(e.converged && e.stable);
      EXPECT_NEAR(e.energy.total(), row.energies[c], row.half_units[c]);
    }
  }
}

// What a saved roadmap records (io/roadmap_file.hpp): the rule the options select, by name.
TEST(QuadratureDescription, NamesTheRuleTheOptionsSelect) {
  EXPECT_EQ(quadrature_description(SolveOptions{}, 16), "gauss-legendre 48");
  EXPECT_EQ(quadrature_description(SolveOptions{}, 8), "gauss-legendre 24");
  SolveOptions composite;
  composite.gauss_spans = 32;
  composite.gauss_points = 4;
  EXPECT_EQ(quadrature_description(composite, 16), "gauss-legendre 32x4");
  SolveOptions simpson;
  simpson.quadrature = Quadrature::simpson;
  EXPECT_EQ(quadrature_description(simpson, 16), "simpson 192");
  simpson.simpson_intervals = 100;
  EXPECT_EQ(quadrature_description(simpson, 16), "simpson 100");
}

}  // namespace
}  // namespace fprm
