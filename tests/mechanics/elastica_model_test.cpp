#include "fprm/mechanics/elastica_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fprm/validation/reference_model.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

using std::numbers::pi;

// The clamped-clamped buckle of modulus k = sin(alpha/2), alpha the largest tangent angle, in
// the elliptic-integral solution sin(theta/2) = k sn(lambda s), one full wave over L:
// lambda L = 4 K(k), x1 = L (2 E(k)/K(k) - 1), end force -B lambda^2 along x1, midpoint height
// 4 k / lambda, curvature 2 k lambda at the clamps, energy 8 B lambda (E - (1 - k^2) K).
struct ClampedBuckle {
  double x1, force, height, end_curvature, energy;
};

ClampedBuckle clamped_buckle(const Plate& plate, double k) {
  const double big_k = std::comp_ellint_1(k), big_e = std::comp_ellint_2(k);
  const double length = plate.length, b = plate.bending_stiffness();
  const double lambda = 4.0 * big_k / length;
  return {length * (2.0 * big_e / big_k - 1.0), -b * lambda * lambda, 4.0 * k / lambda,
          2.0 * k * lambda, 8.0 * b * lambda * (big_e - (1.0 - k * k) * big_k)};
}

double largest_node_gap(const Eigen::Matrix2Xd& a, const Eigen::Matrix2Xd& b) {
  return (a - b).colwise().norm().maxCoeff();
}

TEST(Elastica, ArcsUnderEndMomentsAreExact) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const double length = plate.length, b = plate.bending_stiffness();
  for (const double turn : {0.3, 1.0, 2.0, pi, 4.5}) {
    const double k = turn / length;
    const Grasp grasp{std::sin(turn) / k, (1.0 - std::cos(turn)) / k, turn};
    const ElasticaSolution e = solver.solve(grasp);
    ASSERT_TRUE(e.converged) << "turn " << turn;
    EXPECT_TRUE(e.stable) << "turn " << turn;
    EXPECT_LT(e.force.norm(), 1e-8 * b / (length * length)) << "turn " << turn;
    EXPECT_NEAR(e.energy, 0.5 * b * k * k * length, 1e-9 * b / length) << "turn " << turn;
    EXPECT_NEAR(e.max_curvature, k, 1e-8 / length) << "turn " << turn;
    double worst = 0.0;  // distance from the circle of radius 1/k centred at (0, 1/k)
    for (Eigen::Index j = 0; j < e.nodes.cols(); ++j)
      worst = std::max(worst,
                       std::abs((e.nodes.col(j) - Eigen::Vector2d(0.0, 1.0 / k)).norm() - 1.0 / k));
    EXPECT_LT(worst, 1e-9 * length) << "turn " << turn;
  }
}

TEST(Elastica, ClampedBucklesMatchTheEllipticIntegralSolution) {
  const Plate plate = test::steel_strip();
  const ElasticaSolver solver(plate);
  const double length = plate.length, b = plate.bending_stiffness();
  // Moduli from a barely buckled plate (x1 = 0.99995 L) to x1 = 0.164 L.
  for (const double k : {0.005, 0.1, 0.3, 0.5, 0.7, 0.8, 0.85}) {
    const ClampedBuckle exact = clamped_buckle(plate, k);
    const ElasticaSolution e = solver.solve(Grasp{exact.x1, 0.0, 0.0});
    ASSERT_TRUE(e.converged) << "k " << k;
    EXPECT_TRUE(e.stable) << "k " << k;
    EXPECT_FALSE(e.self_crossing) << "k " << k;
    EXPECT_NEAR(e.force.x(), exact.force, 1e-6 * std::abs(exact.force)) << "k " << k;
    EXPECT_NEAR(e.force.y(), 0.0, 1e-6 * std::abs(exact.force)) << "k " << k;
    EXPECT_NEAR(e.nodes(1, e.nodes.cols() / 2), exact.height, 1e-6 * length) << "k " << k;
    EXPECT_NEAR(e.curvature[0], exact.end_curvature, 1e-6 / length) << "k " << k;
    EXPECT_NEAR(e.energy, exact.energy, 1e-6 * exact.energy) << "k " << k;
  }
  // The Euler load 4 pi^2 B / L^2 is the limit of a vanishing buckle.
  const ElasticaSolution onset = solver.solve(Grasp{clamped_buckle(plate, 1e-3).x1, 0.0, 0.0});
  const double euler = 4.0 * pi * pi * b / (length * length);
  EXPECT_NEAR(onset.force.x(), -euler, 1e-5 * euler);
  // Below x1 ~ 0.14 L the two lobes of the buckle pass through each other (k > 0.857).
  const ElasticaSolution crossed = solver.solve(Grasp{clamped_buckle(plate, 0.87).x1, 0.0, 0.0});
  EXPECT_TRUE(crossed.converged);
  EXPECT_TRUE(crossed.self_crossing);
}

TEST(Elastica, ConjugatePointsSeparateTheBucklingModes) {
  const Plate plate = test::steel_strip();
  const ElasticaSolver solver(plate);
  const std::vector<ElasticaSolution> all = solver.equilibria(Grasp{0.6, 0.0, 0.0});
  // The two mirror-image first-mode buckles (stable) and above them the S-shaped second mode,
  // one conjugate point (unstable), at about 8.18 pi^2 B / L^2 instead of 4 pi^2.
  ASSERT_GE(all.size(), 3u);
  EXPECT_TRUE(all[0].stable);
  EXPECT_TRUE(all[1].stable);
  EXPECT_NEAR(all[0].energy, all[1].energy, 1e-9 * all[0].energy);
  EXPECT_NEAR(all[0].nodes(1, 256), -all[1].nodes(1, 256), 1e-9);
  EXPECT_EQ(all[2].conjugate_points, 1);
  EXPECT_FALSE(all[2].stable);
  EXPECT_GT(all[2].energy, all[0].energy);
  EXPECT_NEAR(all[2].nodes(1, 256), 0.0, 1e-9);  // antisymmetric: through the midpoint
  // The default is the stable buckle towards +x3.
  const ElasticaSolution chosen = solver.solve(Grasp{0.6, 0.0, 0.0});
  EXPECT_GT(chosen.nodes(1, 256), 0.0);
  EXPECT_EQ(chosen.conjugate_points, 0);
}

TEST(Elastica, CompressiveAndTiltedGraspsGiveStableUncrossedShapes) {
  const Plate plate = test::steel_strip();
  const ElasticaSolver solver(plate);
  std::vector<Grasp> grasps;
  for (double x1 = 0.2; x1 <= 0.951; x1 += 0.05) grasps.push_back({x1, 0.0, 0.0});
  for (const Grasp g : {Grasp{0.3, 0.1, 0.5}, Grasp{0.5, -0.1, -0.8}, Grasp{0.4, 0.2, 1.2},
                        Grasp{0.7, 0.0, 0.6}, Grasp{0.25, 0.05, -0.4}})
    grasps.push_back(g);
  for (const Grasp& g : grasps) {
    const ElasticaSolution e = solver.solve(g);
    ASSERT_TRUE(e.converged) << g.x1 << " " << g.x3 << " " << g.theta;
    EXPECT_TRUE(e.stable) << g.x1 << " " << g.x3 << " " << g.theta;
    EXPECT_FALSE(e.self_crossing) << g.x1 << " " << g.x3 << " " << g.theta;
    EXPECT_NEAR(e.angle[e.angle.size() - 1], g.theta, 1e-9);
    EXPECT_NEAR(e.nodes(0, e.nodes.cols() - 1), g.x1, 1e-9 * plate.length);
  }
}

TEST(Elastica, ForceIsTheGraspDerivativeOfTheEnergy) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const Grasp grasp{0.3, 0.06, 0.7};
  const ElasticaSolution e = solver.solve(grasp);
  ASSERT_TRUE(e.stable);
  const double h = 1e-6;
  const auto energy_at = [&](Grasp g) { return solver.solve(g, e.curvature[0], e.force).energy; };
  Grasp plus = grasp, minus = grasp;
  plus.x1 += h;
  minus.x1 -= h;
  EXPECT_NEAR((energy_at(plus) - energy_at(minus)) / (2 * h), e.force.x(), 1e-5 * e.force.norm());
  plus = minus = grasp;
  plus.x3 += h;
  minus.x3 -= h;
  EXPECT_NEAR((energy_at(plus) - energy_at(minus)) / (2 * h), e.force.y(), 1e-5 * e.force.norm());
  plus = minus = grasp;
  plus.theta += h;
  minus.theta -= h;
  EXPECT_NEAR((energy_at(plus) - energy_at(minus)) / (2 * h), e.end_moment,
              1e-5 * std::abs(e.end_moment));
}

TEST(Elastica, AgreesWithTheReferenceModel) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  for (const Grasp g : {Grasp{0.4, 0.05, 0.5}, Grasp{0.45, 0.0, 0.0}, Grasp{0.15, 0.16, pi}}) {
    const ElasticaSolution e = solver.solve(g);
    ASSERT_TRUE(e.stable);
    const ReferenceSolution r = solve_reference(plate, g, {}, &e.nodes);
    ASSERT_TRUE(r.converged && r.stable);
    // The discrete reference (N = 400) is O(1/N^2) away: 2e-5 in energy, ~1e-5 L in shape.
    EXPECT_NEAR(r.energy.total(), e.energy, 5e-5 * e.energy) << g.x1;
    const Eigen::Matrix2Xd exact = resample_by_arc_length(e.nodes, 400);
    EXPECT_LT(largest_node_gap(r.nodes, exact), 1e-4 * plate.length) << g.x1;
  }
}

TEST(Elastica, StartsFromACurveReachTheSameBranch) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const Grasp grasp{0.35, 0.0, 0.0};
  const ElasticaSolution e = solver.solve(grasp);
  Eigen::Matrix2Xd rough = e.nodes;
  for (Eigen::Index j = 1; j + 1 < rough.cols(); ++j)
    rough(1, j) *= 1.0 + 0.05 * std::sin(0.1 * static_cast<double>(j));
  const ElasticaSolution again = solver.solve(grasp, rough);
  ASSERT_TRUE(again.converged);
  EXPECT_LT(largest_node_gap(again.nodes, e.nodes), 1e-9 * plate.length);
}

TEST(Elastica, IntegratedWrenchesAreTheEquilibriaOfTheirGrasps) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const double length = plate.length, scale = plate.bending_stiffness() / (length * length);
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int stable = 0, unstable = 0;
  for (int trial = 0; trial < 40; ++trial) {
    // Curvatures up to 8/L and forces up to 60 B/L^2 (past the second buckling load of the
    // clamped rod, ~8.2 pi^2): tilted shapes, buckles, S-shapes and saddles alike.
    const double kappa0 = 8.0 * unit(engine) / length;
    const Eigen::Vector2d force = 60.0 * scale * Eigen::Vector2d(unit(engine), unit(engine));
    const ElasticaSolution e = solver.integrate(kappa0, force);
    ASSERT_TRUE(e.converged);
    EXPECT_EQ(e.iterations, 0);
    EXPECT_NEAR(e.grasp.x1, e.nodes(0, e.nodes.cols() - 1), 0.0);
    EXPECT_NEAR(e.grasp.theta, e.angle[e.angle.size() - 1], 0.0);
    // Shooting at the grasp from a start 1e-3 away finds the same equilibrium and verdict.
    const ElasticaSolution again = solver.solve(e.grasp, kappa0 + 1e-3 / length,
                                                force + 1e-3 * scale * Eigen::Vector2d(1.0, -1.0));
    ASSERT_TRUE(again.converged) << "trial " << trial;
    EXPECT_LT(largest_node_gap(again.nodes, e.nodes), 1e-8 * length) << "trial " << trial;
    EXPECT_LT((again.force - e.force).norm(), 1e-7 * scale) << "trial " << trial;
    EXPECT_NEAR(again.energy, e.energy, 1e-9 * e.energy) << "trial " << trial;
    EXPECT_NEAR(again.max_curvature, e.max_curvature, 1e-7 / length) << "trial " << trial;
    EXPECT_EQ(again.stable, e.stable) << "trial " << trial;
    EXPECT_EQ(again.conjugate_points, e.conjugate_points) << "trial " << trial;
    EXPECT_EQ(again.self_crossing, e.self_crossing) << "trial " << trial;
    EXPECT_NEAR(again.end_moment, e.end_moment, 1e-7 * scale * length) << "trial " << trial;
    (e.stable ? stable : unstable) += 1;
  }
  // Both verdicts occur, so the comparison of verdicts above is not vacuous.
  EXPECT_GE(stable, 5);
  EXPECT_GE(unstable, 5);
}

TEST(Elastica, IntegratedArcsEndAtTheClosedFormGrasp) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const double length = plate.length, b = plate.bending_stiffness();
  for (const double turn : {-2.0, 0.5, 1.0, pi, 4.5}) {
    const double k = turn / length;
    const ElasticaSolution e = solver.integrate(k, Eigen::Vector2d::Zero());
    EXPECT_NEAR(e.grasp.x1, std::sin(turn) / k, 1e-10 * length) << "turn " << turn;
    EXPECT_NEAR(e.grasp.x3, (1.0 - std::cos(turn)) / k, 1e-10 * length) << "turn " << turn;
    EXPECT_NEAR(e.grasp.theta, turn, 1e-12) << "turn " << turn;
    EXPECT_NEAR(e.energy, 0.5 * b * k * k * length, 1e-10 * b / length) << "turn " << turn;
    EXPECT_NEAR(e.max_curvature, std::abs(k), 1e-12 / length) << "turn " << turn;
    EXPECT_NEAR(e.end_moment, b * k, 1e-10 * b / length) << "turn " << turn;
    EXPECT_TRUE(e.stable) << "turn " << turn;
    EXPECT_FALSE(e.self_crossing) << "turn " << turn;
  }
  // Past one full turn the arc runs over its own start.
  EXPECT_TRUE(solver.integrate(7.0 / length, Eigen::Vector2d::Zero()).self_crossing);
}

TEST(Elastica, IntegratedBucklingModesKeepTheirStability) {
  // The belt (L = 0.5 m) rather than a 1 m plate, so that a force mistaken by a factor of L
  // lands elsewhere.
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const std::vector<ElasticaSolution> all = solver.equilibria(Grasp{0.3, 0.0, 0.0});
  ASSERT_GE(all.size(), 3u);
  // The first-mode buckle from its wrench: stable, and at its grasp.
  const ElasticaSolution first = solver.integrate(all[0].curvature[0], all[0].force);
  EXPECT_TRUE(first.stable);
  EXPECT_EQ(first.conjugate_points, 0);
  EXPECT_NEAR(first.grasp.x1, 0.3, 1e-9);
  EXPECT_NEAR(first.grasp.x3, 0.0, 1e-9);
  // The S-shaped second mode: one conjugate point, unstable.
  const ElasticaSolution second = solver.integrate(all[2].curvature[0], all[2].force);
  EXPECT_EQ(second.conjugate_points, 1);
  EXPECT_FALSE(second.stable);
  // The first-mode wrench with twice its force: a shape past its first conjugate point.
  const ElasticaSolution pushed = solver.integrate(all[0].curvature[0], 2.0 * all[0].force);
  EXPECT_GE(pushed.conjugate_points, 1);
  EXPECT_FALSE(pushed.stable);
}

TEST(Elastica, SelfCrossingIsDetected) {
  Eigen::Matrix2Xd loop(2, 5);
  loop << 0, 2, 2, 1, 1,  //
      0, 0, 1, 1, -1;
  EXPECT_TRUE(polyline_crosses_itself(loop));
  Eigen::Matrix2Xd hook(2, 4);
  hook << 0, 2, 2, 1,  //
      0, 0, 1, 1;
  EXPECT_FALSE(polyline_crosses_itself(hook));
}

// The pruned test (only segments more than a half turn apart) against every pair, on random
// polylines that turn gently, sharply and back on themselves, with coincident vertices among them.
TEST(Elastica, SelfCrossingAgreesWithTestingEveryPair) {
  const auto every_pair = [](const Eigen::Matrix2Xd& curve) {
    const auto orient = [](const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                           const Eigen::Vector2d& r) {
      const double v = (q - p).x() * (r - p).y() - (q - p).y() * (r - p).x();
      return (v > 0.0) - (v < 0.0);
    };
    for (Eigen::Index i = 0; i + 1 < curve.cols(); ++i)
      for (Eigen::Index j = i + 2; j + 1 < curve.cols(); ++j) {
        const Eigen::Vector2d a = curve.col(i), b = curve.col(i + 1), c = curve.col(j),
                              d = curve.col(j + 1);
        if (orient(a, b, c) * orient(a, b, d) < 0 && orient(c, d, a) * orient(c, d, b) < 0)
          return true;
      }
    return false;
  };
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int crossing = 0, clear = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const int vertices = 4 + trial % 60;
    const double turn = 0.05 + 0.5 * (trial % 7);  // largest turn per vertex, rad
    Eigen::Matrix2Xd curve(2, vertices);
    curve.col(0).setZero();
    double angle = 0.0;
    for (int k = 1; k < vertices; ++k) {
      angle += turn * unit(random);
      const double length = trial % 11 == 0 && k % 5 == 0 ? 0.0 : 1.0 + 0.5 * unit(random);
      curve.col(k) = curve.col(k - 1) + length * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    }
    const bool expected = every_pair(curve);
    ASSERT_EQ(polyline_crosses_itself(curve), expected) << "trial " << trial;
    (expected ? crossing : clear) += 1;
  }
  EXPECT_GT(crossing, 300);
  EXPECT_GT(clear, 300);
  // Hairpins whose arc turns by pi + excess in 16 chords, then run straight back 12 units: they
  // cross their first segment only when they turn by more than a half turn, just past it here.
  const auto hairpin = [](double excess) {
    Eigen::Matrix2Xd curve(2, 20);
    curve.col(0) << 0.0, 0.0;
    for (int k = 0; k <= 16; ++k) {
      const double a = -pi / 2 + (pi + excess) * k / 16.0;
      curve.col(1 + k) << 10.0 + std::cos(a), 1.0 + std::sin(a);
    }
    const double back = pi / 2 + excess;  // the direction after the arc
    curve.col(18) = curve.col(17) + 12.0 * Eigen::Vector2d(-std::sin(back), std::cos(back));
    curve.col(19) = curve.col(18) + Eigen::Vector2d(0.0, -1.0);
    return curve;
  };
  EXPECT_TRUE(polyline_crosses_itself(hairpin(0.3)));
  EXPECT_FALSE(polyline_crosses_itself(hairpin(-0.3)));
}

}  // namespace
}  // namespace fprm
