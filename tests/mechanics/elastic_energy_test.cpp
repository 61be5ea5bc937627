#include "fprm/mechanics/elastic_energy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>

#include "fprm/mechanics/grasp.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

Plate belt(int control_points, double thickness = 0.0005) {
  return Plate{0.5, 0.06, thickness, *material_preset("spring_steel"), control_points};
}

// A bent, unevenly spaced shape: the straight plate plus a smooth bend plus seeded noise of
// 3 % of L, so every term of the energy and its derivatives is exercised.
ControlPoints random_shape(const Plate& plate, unsigned seed) {
  std::mt19937 engine(seed);
  std::uniform_real_distribution<double> noise(-0.03, 0.03);
  const int n = plate.degree();
  ControlPoints p(2, n + 1);
  for (int i = 0; i <= n; ++i) {
    const double u = static_cast<double>(i) / n;
    p.col(i) << plate.length * (0.9 * u + noise(engine)),
        plate.length * (0.2 * std::sin(3.0 * u) + noise(engine));
  }
  return p;
}

// Central differences of U (and of its gradient) over the free coordinates.
Eigen::VectorXd numeric_gradient(const ElasticEnergy& energy, const ControlPoints& p, double step) {
  const Eigen::VectorXd q = energy.free_coordinates_of(p);
  Eigen::VectorXd g(q.size());
  ControlPoints moved = p;
  for (int k = 0; k < q.size(); ++k) {
    Eigen::VectorXd plus = q, minus = q;
    plus[k] += step;
    minus[k] -= step;
    energy.set_free_coordinates(plus, moved);
    const double up = energy.evaluate(moved, nullptr, nullptr);
    energy.set_free_coordinates(minus, moved);
    const double down = energy.evaluate(moved, nullptr, nullptr);
    g[k] = (up - down) / (2.0 * step);
  }
  return g;
}

Eigen::MatrixXd numeric_hessian(const ElasticEnergy& energy, const ControlPoints& p, double step) {
  const Eigen::VectorXd q = energy.free_coordinates_of(p);
  Eigen::MatrixXd h(q.size(), q.size());
  ControlPoints moved = p;
  Eigen::VectorXd up, down;
  for (int k = 0; k < q.size(); ++k) {
    Eigen::VectorXd plus = q, minus = q;
    plus[k] += step;
    minus[k] -= step;
    energy.set_free_coordinates(plus, moved);
    energy.evaluate(moved, &up, nullptr);
    energy.set_free_coordinates(minus, moved);
    energy.evaluate(moved, &down, nullptr);
    h.col(k) = (up - down) / (2.0 * step);
  }
  return h;
}

// Thin (stretching-dominated) and thick (bending comparable) plates, so an error in either term
// shows up above the 1e-6 relative bar.
class EnergyDerivatives : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(EnergyDerivatives, GradientAndHessianMatchCentralDifferences) {
  const auto [count, thickness] = GetParam();
  const Plate plate = belt(count, thickness);
  const ElasticEnergy energy(plate, 64);
  for (unsigned seed = 1; seed <= 3; ++seed) {
    const ControlPoints p = random_shape(plate, seed);
    Eigen::VectorXd g;
    Eigen::MatrixXd h;
    energy.evaluate(p, &g, &h);
    ASSERT_EQ(g.size(), plate.free_coordinates());
    const double step = 1e-6 * plate.length;
    EXPECT_TRUE(test::relatively_near(g, numeric_gradient(energy, p, step), 1e-6))
        << "seed " << seed;
    EXPECT_TRUE(test::relatively_near(h, numeric_hessian(energy, p, step), 1e-6))
        << "seed " << seed;
    EXPECT_TRUE(test::near(h, h.transpose(), 1e-12 * h.cwiseAbs().maxCoeff()));
  }
}

INSTANTIATE_TEST_SUITE_P(Counts, EnergyDerivatives,
                         ::testing::Combine(::testing::Values(5, 8, 10, 16),
                                            ::testing::Values(0.0005, 0.05)));

TEST(ElasticEnergy, GradientAllMatchesCentralDifferencesOverEveryControlPoint) {
  for (const int count : {5, 8, 16}) {
    const Plate plate = belt(count, 0.02);
    const ElasticEnergy energy(plate, 64);
    const ControlPoints p = random_shape(plate, 7);
    const Eigen::Matrix2Xd g = energy.gradient_all(p);
    Eigen::Matrix2Xd numeric(2, count);
    const double step = 1e-6 * plate.length;
    for (int i = 0; i < count; ++i) {
      for (int axis = 0; axis < 2; ++axis) {
        ControlPoints plus = p, minus = p;
        plus(axis, i) += step;
        minus(axis, i) -= step;
        numeric(axis, i) =
            (energy.evaluate(plus, nullptr, nullptr) - energy.evaluate(minus, nullptr, nullptr)) /
            (2.0 * step);
      }
    }
    EXPECT_TRUE(test::relatively_near(g, numeric, 1e-6)) << count << " control points";
    // The free part of gradient_all is the free gradient, in the documented order.
    Eigen::VectorXd free;
    energy.evaluate(p, &free, nullptr);
    const int m = count - 4;
    EXPECT_TRUE(test::relatively_near(free.head(m), g.row(0).segment(2, m).transpose(), 1e-14));
    EXPECT_TRUE(test::relatively_near(free.tail(m), g.row(1).segment(2, m).transpose(), 1e-14));
  }
}

// The gradient's rate along a motion of every control point (the fixed ones included, as a
// grasp step moves them) against central differences of the gradient, on thin and thick plates.
TEST(ElasticEnergy, GradientRateAlongAMotionMatchesCentralDifferences) {
  for (const double thickness : {0.0005, 0.05}) {
    for (const int count : {5, 8, 16}) {
      const Plate plate = belt(count, thickness);
      const ElasticEnergy energy(plate, 64);
      const ControlPoints p = random_shape(plate, 5);
      const ControlPoints motion = random_shape(plate, 9) - random_shape(plate, 13);
      // Also a grasp step's motion: only P(n-1) and Pn move, one of them along x1 only.
      ControlPoints step_motion = ControlPoints::Zero(2, count);
      step_motion.col(count - 1) = motion.col(count - 1);
      step_motion(0, count - 2) = motion(0, count - 2);
      const double step = 1e-6;  // times a motion of ~3 % of L per coordinate
      for (const ControlPoints* along : {&motion, &std::as_const(step_motion)}) {
        Eigen::VectorXd up, down;
        energy.evaluate(p + step * *along, &up, nullptr);
        energy.evaluate(p - step * *along, &down, nullptr);
        EXPECT_TRUE(test::relatively_near(energy.gradient_rate(p, *along),
                                          (up - down) / (2.0 * step), 1e-6))
            << count << " control points, h = " << thickness
            << (along == &motion ? "" : ", a grasp step");
      }
    }
  }
}

TEST(ElasticEnergy, StraightUndeformedPlateHasNoEnergy) {
  const Plate plate = belt(8);
  ControlPoints p(2, 8);
  for (int i = 0; i < 8; ++i) p.col(i) << i * plate.length / 7, 0.0;
  const ElasticEnergy energy(plate, 64);
  const EnergyParts parts = energy.parts(p);
  EXPECT_EQ(parts.bending, 0.0);
  EXPECT_LT(parts.stretching, 1e-25);
  Eigen::VectorXd g;
  energy.evaluate(p, &g, nullptr);
  EXPECT_LT(g.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ElasticEnergy, UniformStretchHasTheMembraneEnergyOfEquationFive) {
  const double s = 2e-3;
  for (const int count : {5, 8, 24}) {
    const Plate plate = belt(count);
    const int n = count - 1;
    ControlPoints p(2, count);
    for (int i = 0; i < count; ++i) p.col(i) << i * (1.0 + s) * plate.length / n, 0.0;
    const double nu = plate.material.poisson_ratio;
    const double expected = plate.material.youngs_modulus * plate.thickness * plate.width *
                            plate.length * s * s / (2.0 * (1.0 - nu * nu));
    const EnergyParts parts = ElasticEnergy(plate, 2).parts(p);
    EXPECT_NEAR(parts.stretching, expected, 1e-12 * expected);
    EXPECT_EQ(parts.bending, 0.0);
  }
}

TEST(ElasticEnergy, BendingScalesAsCubeOfThicknessStretchingLinearlyBothLinearInWidth) {
  const Plate thin = belt(10, 0.0005);
  const ControlPoints p = random_shape(thin, 11);
  const EnergyParts base = ElasticEnergy(thin, 64).parts(p);
  Plate thick = thin;
  thick.thickness *= 2.0;
  const EnergyParts doubled_h = ElasticEnergy(thick, 64).parts(p);
  EXPECT_NEAR(doubled_h.bending / base.bending, 8.0, 1e-12);
  EXPECT_NEAR(doubled_h.stretching / base.stretching, 2.0, 1e-12);
  Plate wide = thin;
  wide.width *= 3.0;
  const EnergyParts tripled_w = ElasticEnergy(wide, 64).parts(p);
  EXPECT_NEAR(tripled_w.bending / base.bending, 3.0, 1e-12);
  EXPECT_NEAR(tripled_w.stretching / base.stretching, 3.0, 1e-12);
  EXPECT_NEAR(stretching_share(base), base.stretching / base.total(), 1e-15);
}

TEST(ElasticEnergy, FreeCoordinatesRoundTripInTheDocumentedOrder) {
  const Plate plate = belt(8);
  const ElasticEnergy energy(plate, 8);
  const ControlPoints p = random_shape(plate, 3);
  const Eigen::VectorXd q = energy.free_coordinates_of(p);
  ASSERT_EQ(q.size(), 8);
  EXPECT_EQ(q[0], p(0, 2));
  EXPECT_EQ(q[3], p(0, 5));
  EXPECT_EQ(q[4], p(1, 2));
  ControlPoints copy = ControlPoints::Zero(2, 8);
  energy.set_free_coordinates(q, copy);
  EXPECT_TRUE(test::near(copy.middleCols(2, 4), p.middleCols(2, 4), 0.0));
  EXPECT_EQ(copy(0, 1), 0.0);
}

TEST(ElasticEnergy, RejectsOddIntervalsAndWrongPointCounts) {
  const Plate plate = belt(8);
  EXPECT_THROW(ElasticEnergy(plate, 63), std::invalid_argument);
  EXPECT_THROW(ElasticEnergy(plate, 0), std::invalid_argument);
  const ElasticEnergy energy(plate, 16);
  EXPECT_THROW(energy.parts(ControlPoints::Zero(2, 7)), std::invalid_argument);
}

}  // namespace
}  // namespace fprm
