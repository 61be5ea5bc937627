#include "fprm/mechanics/wrench_sampler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "fprm/mechanics/arc_length_resampling.hpp"
#include "fprm/validation/reference_model.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

using std::numbers::pi;

// Largest distance of the midline from the line through the origin along `force`, m.
double distance_from_force_line(const ElasticaSolution& e, const Eigen::Vector2d& force) {
  const Eigen::Vector2d u = force.normalized();
  double worst = 0.0;
  for (Eigen::Index j = 0; j < e.nodes.cols(); ++j)
    worst = std::max(worst, std::abs(u.x() * e.nodes(1, j) - u.y() * e.nodes(0, j)));
  return worst;
}

// Largest turn of the polyline per unit length over two consecutive chords, 1/m: the curvature
// from the nodes alone.
double polyline_curvature(const Eigen::Matrix2Xd& nodes) {
  double worst = 0.0;
  for (Eigen::Index j = 1; j + 1 < nodes.cols(); ++j) {
    const Eigen::Vector2d a = nodes.col(j) - nodes.col(j - 1), b = nodes.col(j + 1) - nodes.col(j);
    const double turn = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    worst = std::max(worst, std::abs(turn) / (0.5 * (a.norm() + b.norm())));
  }
  return worst;
}

// Whether the discrete reference elastica (400 segments, sparse Newton with a Cholesky test;
// validation/) started at e's midline stays there (within 1e-3 L) with a positive definite
// Hessian: a stability verdict independent of the conjugate points. From a stable sample it
// converges in 7-21 iterations (measured); 40 stops the long walks away from saddles.
bool reference_holds(const Plate& plate, const ElasticaSolution& e) {
  ReferenceOptions options;
  options.max_iterations = 40;
  const ReferenceSolution r = solve_reference(plate, e.grasp, options, &e.nodes);
  const Eigen::Matrix2Xd exact = resample_by_arc_length(e.nodes, 400);
  return r.converged && r.stable &&
         (r.nodes - exact).colwise().norm().maxCoeff() < 1e-3 * plate.length;
}

// Whether e lies at a fold of its grasp: another equilibrium of the grasp, of the other
// stability, has e's energy to 1e-5. There the discrete model, O(1/N^2) away, may have no
// minimum (or no saddle) at all.
bool at_a_fold(const ElasticaSolver& solver, const ElasticaSolution& e) {
  for (const ElasticaSolution& f : solver.equilibria(e.grasp))
    if (f.stable != e.stable && std::abs(f.energy - e.energy) <= 1e-5 * e.energy) return true;
  return false;
}

TEST(WrenchSampler, BoundsComeFromThePlate) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const WrenchSampler sampler(solver);
  EXPECT_EQ(sampler.curvature_bound(), plate.curvature_limit());
  const double k = plate.curvature_limit() * plate.length;  // 12 for the belt
  EXPECT_NEAR(sampler.force_bound(),
              2.0 * k * k * plate.bending_stiffness() / (plate.length * plate.length),
              1e-12 * sampler.force_bound());
}

TEST(WrenchSampler, SamplesDependOnlyOnSeedAndIndex) {
  const ElasticaSolver solver(test::spring_steel_belt());
  const WrenchSampler sampler(solver);
  const WrenchSamples all = sampler.sample(3, 0, 60);
  const WrenchSamples tail = sampler.sample(3, 30, 30);
  EXPECT_EQ(all.drawn, 60u);
  std::size_t in_tail = 0;
  for (std::size_t i = 0; i < all.kept.size(); ++i) {
    if (all.indices[i] < 30) continue;
    ASSERT_LT(in_tail, tail.kept.size());
    EXPECT_EQ(tail.indices[in_tail], all.indices[i]);
    EXPECT_EQ(tail.kept[in_tail].nodes, all.kept[i].nodes);
    ++in_tail;
  }
  EXPECT_EQ(in_tail, tail.kept.size());
  // Backwards, one at a time: the same wrenches bit for bit.
  for (std::uint64_t index = 60; index-- > 0;) {
    const StartWrench a = sampler.draw(3, index), b = sampler.draw(3, index);
    EXPECT_EQ(a.curvature, b.curvature);
    EXPECT_EQ(a.force, b.force);
  }
  EXPECT_NE(sampler.draw(3, 5).curvature, sampler.draw(4, 5).curvature);
  EXPECT_NE(sampler.draw(3, 5).curvature, sampler.draw(3, 6).curvature);
}

TEST(WrenchSampler, KeptSamplesAreStableAndAdmissibleByIndependentChecks) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const WrenchSampler sampler(solver);
  const WrenchSamples s = sampler.sample(11, 0, 400);
  ASSERT_GE(s.kept.size(), 20u);
  std::size_t rejected = 0;
  for (const std::size_t count : s.rejected) rejected += count;
  EXPECT_EQ(s.drawn, s.kept.size() + rejected);
  EXPECT_EQ(s.rejected_by(WrenchRejection::outside_box), 0u);  // no box
  int buckled = 0, tilted = 0, folds = 0;
  for (const ElasticaSolution& e : s.kept) {
    // Curvature from the nodes' turning angles, self-crossing on every segment, stability from
    // the discrete model but at folds.
    EXPECT_LE(polyline_curvature(e.nodes), plate.curvature_limit() * (1.0 + 1e-3));
    EXPECT_FALSE(polyline_crosses_itself(e.nodes));
    if (!reference_holds(plate, e)) {
      EXPECT_TRUE(at_a_fold(solver, e))
          << "grasp " << e.grasp.x1 << " " << e.grasp.x3 << " " << e.grasp.theta;
      ++folds;
    }
    buckled += e.grasp.x1 < 0.8 * plate.length;
    tilted += std::abs(e.grasp.theta) > 1.0;
  }
  EXPECT_LE(folds, 2);
  // The manifold beyond the nearly straight plate: buckles and tilted ends.
  EXPECT_GE(buckled, 5);
  EXPECT_GE(tilted, 5);
  // Each limit rejects some of the draws.
  EXPECT_GT(s.rejected_by(WrenchRejection::curvature), 0u);
  EXPECT_GT(s.rejected_by(WrenchRejection::unstable), 0u);
  EXPECT_GT(s.rejected_by(WrenchRejection::self_crossing), 0u);
}

TEST(WrenchSampler, RejectedUnstableSamplesAreUnstableInTheDiscreteModel) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const WrenchSampler sampler(solver);
  int unstable = 0, folds = 0;
  for (std::uint64_t index = 0; index < 200; ++index) {
    const StartWrench w = sampler.draw(11, index);
    const ElasticaSolution e = solver.integrate(w.curvature, w.force);
    if (sampler.judge(e, std::nullopt) != WrenchRejection::unstable) continue;
    ++unstable;
    if (reference_holds(plate, e)) {
      EXPECT_TRUE(at_a_fold(solver, e)) << "index " << index;
      ++folds;
    }
  }
  EXPECT_GE(unstable, 20);
  EXPECT_LE(folds, 2);
}

TEST(WrenchSampler, RejectsWhatItMust) {
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const WrenchSampler sampler(solver);
  const double limit = plate.curvature_limit(), length = plate.length;
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  EXPECT_EQ(sampler.judge(solver.integrate(0.9 * limit * 0.5, zero), std::nullopt),
            WrenchRejection::none);
  EXPECT_EQ(sampler.judge(solver.integrate(1.01 * limit, zero), std::nullopt),
            WrenchRejection::curvature);
  // A turn of 7 rad (within the belt's 12 rad limit): a stable arc over its own start.
  EXPECT_EQ(sampler.judge(solver.integrate(7.0 / length, zero), std::nullopt),
            WrenchRejection::self_crossing);
  // The S-shaped second buckling mode, curvature within the limit: unstable.
  const std::vector<ElasticaSolution> modes = solver.equilibria(Grasp{0.8 * length, 0.0, 0.0});
  ASSERT_GE(modes.size(), 3u);
  ASSERT_EQ(modes[2].conjugate_points, 1);
  const ElasticaSolution s_shape = solver.integrate(modes[2].curvature[0], modes[2].force);
  ASSERT_LE(s_shape.max_curvature, limit);
  EXPECT_EQ(sampler.judge(s_shape, std::nullopt), WrenchRejection::unstable);
  // The box: a quarter arc ends at theta = pi/2, outside a box of |theta| <= 1.
  const GraspBounds box{Grasp{-length, -length, -1.0}, Grasp{length, length, 1.0}};
  const ElasticaSolution quarter = solver.integrate(0.5 * pi / length, zero);
  EXPECT_EQ(sampler.judge(quarter, box), WrenchRejection::outside_box);
  EXPECT_EQ(sampler.judge(quarter, std::nullopt), WrenchRejection::none);
  const WrenchSamples boxed = sampler.sample(11, 0, 200, box);
  EXPECT_GT(boxed.rejected_by(WrenchRejection::outside_box), 0u);
  for (const ElasticaSolution& e : boxed.kept) EXPECT_TRUE(box.contains(e.grasp));
}

TEST(WrenchSampler, LargerForcesAdmitOnlyNearlyStraightPlates) {
  // The derivation of force_bound(): within the curvature limit K / L, an equilibrium under the
  // force n stays within 2 K B / (L |n|) of the force's line through the clamp, and that line
  // is within 2 asin(K / sqrt(|n| L^2 / B)) of the clamp's tangent.
  const Plate plate = test::spring_steel_belt();
  const ElasticaSolver solver(plate);
  const WrenchSampler sampler(solver);
  const double length = plate.length, b = plate.bending_stiffness();
  const double k = plate.curvature_limit() * length;
  std::mt19937_64 engine(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int admissible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double magnitude = sampler.force_bound() * (1.0 + 3.0 * unit(engine));
    // Directions near the tangent, where admissible ones exist, in either sense along it.
    const double direction = (unit(engine) < 0.5 ? 0.0 : pi) + 0.6 * (2.0 * unit(engine) - 1.0);
    const Eigen::Vector2d force =
        magnitude * Eigen::Vector2d(std::cos(direction), std::sin(direction));
    const ElasticaSolution e = solver.integrate(k / length * (2.0 * unit(engine) - 1.0), force);
    if (e.max_curvature > plate.curvature_limit()) continue;
    ++admissible;
    EXPECT_LE(distance_from_force_line(e, force), 2.0 * k * b / (length * magnitude) * 1.0001);
    EXPECT_LT(distance_from_force_line(e, force), length / k);
    const double beta = std::min(std::abs(std::remainder(direction, pi)), pi / 2);
    EXPECT_LE(beta, 2.0 * std::asin(k / std::sqrt(magnitude * length * length / b)) + 1e-9);
  }
  EXPECT_GE(admissible, 10);
}

}  // namespace
}  // namespace fprm
