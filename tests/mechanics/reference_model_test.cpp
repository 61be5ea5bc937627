#include "fprm/validation/reference_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fprm/validation/reference_energy.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

using std::numbers::pi;

// The spring-steel belt of the convergence study (docs/mechanics.md).
Plate belt(double thickness = 0.0005) {
  return Plate{0.5, 0.06, thickness, *material_preset("spring_steel"), 24};
}

// A wavy, slightly stretched node set ending at the grasp, for derivative checks.
Eigen::Matrix2Xd random_nodes(const Plate& plate, const Grasp& grasp, int segments, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  Eigen::Matrix2Xd nodes = reference_default_start(plate, grasp, segments);
  const double l = plate.length / segments;
  for (int j = 1; j < segments; ++j) nodes.col(j) += l * Eigen::Vector2d(jitter(rng), jitter(rng));
  return nodes;
}

TEST(ReferenceEnergy, GradientAndHessianMatchCentralDifferences) {
  const Plate plate = belt();
  const Grasp grasp{0.4, 0.05, 0.5};
  const int segments = 12;
  const ReferenceEnergy energy(plate, grasp, segments);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Eigen::VectorXd q =
        ReferenceEnergy::free_from_nodes(random_nodes(plate, grasp, segments, seed));
    Eigen::VectorXd gradient, scratch;
    Eigen::SparseMatrix<double> hessian;
    energy.evaluate(energy.nodes_from_free(q), gradient, &hessian);
    const double step = 1e-7 * plate.length;
    Eigen::VectorXd numeric_gradient(q.size());
    Eigen::MatrixXd numeric_hessian(q.size(), q.size());
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      Eigen::VectorXd plus = q, minus = q;
      plus[k] += step;
      minus[k] -= step;
      Eigen::VectorXd g_plus, g_minus;
      const double u_plus = energy.evaluate(energy.nodes_from_free(plus), g_plus, nullptr);
      const double u_minus = energy.evaluate(energy.nodes_from_free(minus), g_minus, nullptr);
      numeric_gradient[k] = (u_plus - u_minus) / (2 * step);
      numeric_hessian.col(k) = (g_plus - g_minus) / (2 * step);
    }
    EXPECT_TRUE(test::relatively_near(gradient, numeric_gradient, 1e-6)) << "seed " << seed;
    EXPECT_TRUE(test::relatively_near(Eigen::MatrixXd(hessian), numeric_hessian, 1e-6))
        << "seed " << seed;
    // The energy value agrees with the sum of its parts.
    const EnergyParts parts = energy.parts(energy.nodes_from_free(q));
    EXPECT_NEAR(energy.evaluate(energy.nodes_from_free(q), scratch, nullptr), parts.total(),
                1e-12 * parts.total());
  }
}

// Grasp on the arc of curvature k through the origin with tangent (1, 0).
Grasp arc_grasp(double k, double length) {
  return Grasp{std::sin(k * length) / k, (1 - std::cos(k * length)) / k, k * length};
}

TEST(ReferenceModel, CircularArcGraspsGiveTheArcAndItsBendingEnergy) {
  const Plate plate = belt();
  const double b = plate.bending_stiffness(), l = plate.length;
  for (const double turn : {0.5, 2.0, 4.0}) {  // total turning kL, radians
    const double k = turn / l;
    for (const int segments : {100, 400}) {
      const ReferenceSolution s = solve_reference(plate, arc_grasp(k, l), {.segments = segments});
      ASSERT_TRUE(s.converged && s.stable) << "turn " << turn << " N " << segments;
      // The constant-turning polygon with the end-node clamps has exactly B k^2 L / 2 (see
      // reference_energy.hpp); what remains is that its nodes lie on a circle of radius
      // R' = R (phi/2) / sin(phi/2) ~ R (1 + phi^2 / 24), phi = kL/N, while the grasp sits on
      // radius R: an O(phi^2) misfit taken up by bending and stretching. Tolerances are a few
      // times phi^2.
      const double phi = turn / segments;
      const double exact = 0.5 * b * k * k * l;
      EXPECT_NEAR(s.energy.total(), exact, 2.0 * phi * phi * exact)
          << "turn " << turn << " N " << segments;
      const Eigen::Vector2d centre(0.0, 1.0 / k);
      for (Eigen::Index j = 0; j < s.nodes.cols(); ++j)
        ASSERT_NEAR((s.nodes.col(j) - centre).norm(), 1.0 / k, phi * phi * l) << "node " << j;
      // Near the clamps the curvature carries an O(1/N^2) error of its own (measured: 1.2 / N^2
      // relative at kL = 0.5).
      EXPECT_NEAR(s.max_curvature, k, (2.0 * phi * phi + 3.0 / (segments * segments)) * k);
      EXPECT_LT(s.max_strain, phi * phi);
    }
  }
}

// Minimum energy at x1 = L (1 - delta) from the default start, or warm-started from `warm`.
ReferenceSolution compressed(const Plate& plate, double delta, int segments,
                             const Eigen::Matrix2Xd* warm = nullptr) {
  return solve_reference(plate, Grasp{plate.length * (1 - delta), 0.0, 0.0}, {.segments = segments},
                         warm);
}

TEST(ReferenceModel, ClampedClampedBucklingForceTendsToEuler) {
  const Plate plate = belt();
  const double l = plate.length;
  const double euler = 4 * pi * pi * plate.bending_stiffness() / (l * l);
  const int segments = 200;
  for (const double delta : {1e-3, 1e-2}) {
    const ReferenceSolution s = compressed(plate, delta, segments);
    ASSERT_TRUE(s.converged && s.stable) << delta;
    // Buckled towards +x3 with the clamped mode's amplitude (2/pi) sqrt(delta) L, not straight.
    const double amplitude = s.nodes.row(1).maxCoeff();
    EXPECT_NEAR(amplitude, 2 / pi * std::sqrt(delta) * l, 0.02 * amplitude) << delta;
    EXPECT_GT(s.nodes.row(1).minCoeff(), -1e-9 * l);
    // End force P = -dU/dx1 by central difference of the minimum energy (warm starts keep the
    // branch). The elastica gives P / P_Euler = 1 + delta / 2 + O(delta^2); N = 200 adds a
    // relative O((2 pi / N)^2 / 12) ~ 1e-4.
    const double h = 1e-5 * delta * l;
    const ReferenceSolution longer = solve_reference(plate, Grasp{l * (1 - delta) + h, 0.0, 0.0},
                                                     {.segments = segments}, &s.nodes);
    const ReferenceSolution shorter = solve_reference(plate, Grasp{l * (1 - delta) - h, 0.0, 0.0},
                                                      {.segments = segments}, &s.nodes);
    const double force = -(longer.energy.total() - shorter.energy.total()) / (2 * h);
    // Measured: 1.000426 at delta = 1e-3, 1.004954 at 1e-2 (and 1.0529 at 0.1: the next term).
    EXPECT_NEAR(force / euler, 1 + delta / 2, 2e-4 + delta * delta / 2) << delta;
  }
}

TEST(ReferenceModel, StraightCompressedStartEscapesTheSaddleToTheSameBuckledMinimum) {
  const Plate plate = belt();
  const double delta = 1e-3;
  const int segments = 100;
  Eigen::Matrix2Xd straight(2, 2);
  straight << 0.0, plate.length * (1 - delta), 0.0, 0.0;
  const ReferenceSolution from_straight = compressed(plate, delta, segments, &straight);
  const ReferenceSolution from_default = compressed(plate, delta, segments);
  ASSERT_TRUE(from_straight.converged && from_straight.stable);
  EXPECT_GT(from_straight.nodes.row(1).cwiseAbs().maxCoeff(), 0.01 * plate.length);
  EXPECT_NEAR(from_straight.energy.total(), from_default.energy.total(),
              1e-9 * from_default.energy.total());
  // Deterministic: the same start gives the same shape again.
  const ReferenceSolution again = compressed(plate, delta, segments, &straight);
  EXPECT_TRUE(test::near(again.nodes, from_straight.nodes, 0.0));
}

TEST(ReferenceModel, EnergyConvergesAtSecondOrderInTheSegmentCount) {
  const Plate plate = belt();
  for (const Grasp& grasp : {Grasp{0.4, 0.05, 0.5}, Grasp{0.15, 0.16, pi}}) {
    const double u200 = solve_reference(plate, grasp, {.segments = 200}).energy.total();
    const double u400 = solve_reference(plate, grasp, {.segments = 400}).energy.total();
    const double u800 = solve_reference(plate, grasp, {.segments = 800}).energy.total();
    const double ratio = (u200 - u400) / (u400 - u800);
    EXPECT_GT(ratio, 3.5) << grasp.x1;
    EXPECT_LT(ratio, 4.5) << grasp.x1;
    // The documented accuracy of the default N = 400: Richardson error estimate below 5e-5.
    EXPECT_LT(std::abs(u400 - u800) * 4 / 3, 5e-5 * u800) << grasp.x1;
  }
}

}  // namespace
}  // namespace fprm
