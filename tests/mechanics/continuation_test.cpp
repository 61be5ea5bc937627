// Predictor–corrector continuation (EquilibriumSolver::solve(grasp, warm_start, warm_grasp)):
// the predictor is a first-order tangent, or of second order with the path's earlier
// equilibrium, and the corrected result is the plain warm start's, fold included.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/mechanics/minimizer.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

Plate belt(int control_points, double thickness = 0.0005) {
  return Plate{0.5, 0.06, thickness, *material_preset("spring_steel"), control_points};
}

// Largest distance between two midlines at equal u, over 201 samples, m.
double curve_distance(const ControlPoints& a, const ControlPoints& b) {
  return (BezierCurve(a).sample(201) - BezierCurve(b).sample(201)).colwise().norm().maxCoeff();
}

Grasp step_from(const Grasp& g, double scale) {
  return {g.x1 + 0.001 * scale, g.x3, g.theta + 0.01 * scale};
}

TEST(Continuation, PredictorErrorIsSecondOrderInTheGraspStep) {
  for (const int count : {8, 16}) {
    const Plate plate = belt(count);
    const EquilibriumSolver solver(plate);
    const Grasp grasp{0.4, 0.05, 0.5};
    const Equilibrium start = solver.solve(grasp);
    ASSERT_TRUE(start.converged && start.stable);
    std::vector<double> errors;
    for (const double scale : {4.0, 2.0, 1.0}) {
      const Grasp next = step_from(grasp, scale);
      const Equilibrium exact = solver.solve(next, start.control_points);
      ASSERT_TRUE(exact.converged && exact.stable);
      const ControlPoints predicted = solver.predicted_start(next, start.control_points, grasp);
      ControlPoints plain = start.control_points;
      apply_grasp(plate, next, plain);
      EXPECT_TRUE(test::near(predicted.col(count - 1), plain.col(count - 1), 0.0));
      const double error = curve_distance(predicted, exact.control_points);
      const double plain_error = curve_distance(plain, exact.control_points);
      std::printf("predictor n+1=%d step x%.0f: predicted %.2e m, plain warm start %.2e m\n", count,
                  scale, error, plain_error);
      EXPECT_LT(error, 0.05 * plain_error);
      errors.push_back(error);
    }
    // Halving the step divides a second-order error by about 4.
    for (std::size_t i = 1; i < errors.size(); ++i) {
      EXPECT_GT(errors[i - 1] / errors[i], 3.0) << count;
      EXPECT_LT(errors[i - 1] / errors[i], 5.5) << count;
    }
  }
}

TEST(Continuation, AlongAGraspPathGivesThePlainWarmStartsShapesInFewerIterations) {
  for (const int count : {8, 16}) {
    const Plate plate = belt(count);
    const EquilibriumSolver solver(plate);
    const Grasp from{0.4, 0.05, 0.5}, to{0.3, 0.15, 1.5};
    const Equilibrium start = solver.solve(from);
    ControlPoints plain = start.control_points, predicted = start.control_points;
    Grasp previous = from;
    int plain_iterations = 0, predictor_iterations = 0;
    double worst = 0.0;
    const int steps = 25;  // 4 mm along x1 and x3, 0.04 rad per step
    for (int k = 1; k <= steps; ++k) {
      const double s = static_cast<double>(k) / steps;
      const Grasp grasp{from.x1 + s * (to.x1 - from.x1), from.x3 + s * (to.x3 - from.x3),
                        from.theta + s * (to.theta - from.theta)};
      const Equilibrium a = solver.solve(grasp, plain);
      const Equilibrium b = solver.solve(grasp, predicted, previous);
      ASSERT_TRUE(a.converged && a.stable && b.converged && b.stable) << count << " step " << k;
      worst = std::max(worst, (a.control_points - b.control_points).cwiseAbs().maxCoeff());
      plain_iterations += a.iterations;
      predictor_iterations += b.iterations;
      plain = a.control_points;
      predicted = b.control_points;
      previous = grasp;
    }
    std::printf(
        "path n+1=%d: %d steps, iterations plain %d, predictor %d, largest difference "
        "%.1e L\n",
        count, steps, plain_iterations, predictor_iterations, worst / plate.length);
    EXPECT_LT(worst, 1e-7 * plate.length) << count;
    EXPECT_LT(predictor_iterations, plain_iterations) << count;
  }
}

// The arch of EquilibriumShapeSolver's planning test: a thin belt shortened to x1 = 0.45,
// buckled up, its second edge turned in steps of 0.02 rad; the arch folds near theta = 1.53 and
// snaps to a shape bowed down. The continuation must snap at the same step as the plain warm
// start, visibly (a large jump between consecutive equilibria), not earlier and not smoothly.
TEST(Continuation, SnapsThroughAtTheSameFoldAsThePlainWarmStart) {
  const Plate plate = belt(10, 2e-4);
  const EquilibriumSolver solver(plate);
  Grasp previous{0.45, 0.0, 0.0};
  const Equilibrium start = solver.solve(previous);
  ASSERT_GT(start.control_points(1, 4), 0.05);
  ControlPoints plain = start.control_points, predicted = start.control_points;
  int plain_jumps = 0, predictor_jumps = 0;
  double jump_theta = 0.0;
  for (int k = 1; k <= 85; ++k) {
    const Grasp grasp{0.45, 0.0, 0.02 * k};
    const Equilibrium a = solver.solve(grasp, plain);
    const Equilibrium b = solver.solve(grasp, predicted, previous);
    ASSERT_TRUE(a.converged && a.stable && b.converged && b.stable) << grasp.theta;
    const double plain_move = curve_distance(plain, a.control_points);
    const double predictor_move = curve_distance(predicted, b.control_points);
    // A quasi-static step of 0.02 rad moves the arch by ~0.01 L; the snap by ~0.3 L.
    if (plain_move > 0.1 * plate.length) {
      ++plain_jumps;
      jump_theta = grasp.theta;
      EXPECT_LT(a.control_points(1, 4), -0.02);  // bowed down after the snap
    }
    if (predictor_move > 0.1 * plate.length) {
      ++predictor_jumps;
      EXPECT_EQ(grasp.theta, jump_theta) << "the continuation snapped at another step";
    }
    EXPECT_LT((a.control_points - b.control_points).cwiseAbs().maxCoeff(), 1e-7 * plate.length)
        << grasp.theta;
    plain = a.control_points;
    predicted = b.control_points;
    previous = grasp;
  }
  std::printf("fold: snap at theta %.2f\n", jump_theta);
  EXPECT_EQ(plain_jumps, 1);
  EXPECT_EQ(predictor_jumps, 1);
  EXPECT_GT(jump_theta, 1.4);
  EXPECT_LT(jump_theta, 1.65);
}

TEST(Continuation, FallsBackToThePlainWarmStartWithoutAStableStartOrForConjugateGradients) {
  const Plate plate = belt(8);
  const EquilibriumSolver solver(plate);
  // The straight plate under end-shortening is a saddle: no tangent to follow.
  ControlPoints straight(2, 8);
  for (int i = 0; i < 8; ++i) straight.col(i) << 0.45 * i / 7.0, 0.0;
  const Grasp shortened{0.45, 0.0, 0.0}, next{0.449, 0.0, 0.01};
  ControlPoints expected = straight;
  apply_grasp(plate, next, expected);
  EXPECT_TRUE(test::near(solver.predicted_start(next, straight, shortened), expected, 0.0));

  SolveOptions options;
  options.method = Minimizer::conjugate_gradient;
  const EquilibriumSolver cg(plate, options);
  const Equilibrium start = cg.solve(Grasp{0.4, 0.05, 0.5});
  const Grasp stepped{0.401, 0.05, 0.51};
  EXPECT_TRUE(
      test::near(cg.solve(stepped, start.control_points, Grasp{0.4, 0.05, 0.5}).control_points,
                 cg.solve(stepped, start.control_points).control_points, 0.0));
}

// On a straight grasp path (x1 down, x3 up, theta up), with the equilibrium one step before
// the warm start known: the second-order prediction's error is third order in the step (halving
// it divides the error by about 8), also when the new step is twice or half the earlier one,
// and far below the first-order prediction's.
TEST(Continuation, SecondOrderPredictorErrorIsThirdOrderInTheGraspStep) {
  for (const int count : {8, 16}) {
    const Plate plate = belt(count);
    const EquilibriumSolver solver(plate);
    const Grasp grasp{0.4, 0.05, 0.5};
    const Equilibrium from = solver.solve(grasp);
    ASSERT_TRUE(from.converged && from.stable);
    for (const double ratio : {1.0, 2.0, 0.5}) {
      std::vector<double> errors;
      for (const double scale : {4.0, 2.0, 1.0}) {
        const auto at = [&](double k) {
          return Grasp{grasp.x1 - 0.001 * scale * k, grasp.x3 + 0.0005 * scale * k,
                       grasp.theta + 0.01 * scale * k};
        };
        const Equilibrium earlier = solver.solve(at(-1.0), from.control_points, grasp);
        const Equilibrium exact = solver.solve(at(ratio), from.control_points, grasp);
        ASSERT_TRUE(earlier.converged && earlier.stable && exact.converged && exact.stable);
        const EarlierShape before{earlier.control_points, at(-1.0)};
        const ControlPoints second =
            solver.predicted_start(at(ratio), from.control_points, grasp, &before);
        const ControlPoints first = solver.predicted_start(at(ratio), from.control_points, grasp);
        const double error = curve_distance(second, exact.control_points);
        std::printf("second-order predictor n+1=%d, ratio %.1f, step x%.0f: %.2e m (first %.2e)\n",
                    count, ratio, scale, error, curve_distance(first, exact.control_points));
        EXPECT_LT(error, 0.1 * curve_distance(first, exact.control_points));
        errors.push_back(error);
      }
      for (std::size_t i = 1; i < errors.size(); ++i) {
        EXPECT_GT(errors[i - 1] / errors[i], 6.0) << count << " ratio " << ratio;
        EXPECT_LT(errors[i - 1] / errors[i], 10.0) << count << " ratio " << ratio;
      }
    }
  }
}

// The second-order prediction needs the three grasps on one line, the warm start's between the
// others; otherwise it is the first-order one, bit for bit.
TEST(Continuation, SecondOrderPredictorNeedsThreeGraspsInALine) {
  const Plate plate = belt(16);
  const EquilibriumSolver solver(plate);
  const Grasp grasp{0.4, 0.05, 0.5}, next = step_from(grasp, 1.0);
  const Equilibrium from = solver.solve(grasp);
  const ControlPoints first = solver.predicted_start(next, from.control_points, grasp);
  const Grasp off_line{grasp.x1 - 0.001, grasp.x3 + 0.001, grasp.theta - 0.01};
  const Grasp same_side = step_from(grasp, 0.5);
  for (const Grasp& earlier_grasp : {off_line, same_side, grasp}) {
    const Equilibrium earlier = solver.solve(earlier_grasp, from.control_points, grasp);
    const EarlierShape before{earlier.control_points, earlier_grasp};
    EXPECT_TRUE(
        test::near(solver.predicted_start(next, from.control_points, grasp, &before), first, 0.0));
  }
  const Grasp behind = step_from(grasp, -1.0);
  const Equilibrium earlier = solver.solve(behind, from.control_points, grasp);
  const EarlierShape before{earlier.control_points, behind};
  EXPECT_FALSE(
      test::near(solver.predicted_start(next, from.control_points, grasp, &before), first, 1e-9));
}

// Along the path of the test above, each step with the equilibrium two steps back: the same
// shapes, to the solver's tolerance, and the same verdicts as the first-order continuation.
TEST(Continuation, SecondOrderAlongAGraspPathGivesTheFirstOrdersShapes) {
  for (const int count : {8, 16, 24}) {
    const Plate plate = belt(count);
    SolveOptions options;
    options.compute_min_eigenvalue = false;
    const EquilibriumSolver solver(plate, options);
    const Grasp from{0.4, 0.05, 0.5}, to{0.3, 0.15, 1.5};
    const int steps = 25;
    std::vector<Grasp> grasps;
    for (int k = 0; k <= steps; ++k) {
      const double s = static_cast<double>(k) / steps;
      grasps.push_back({from.x1 + s * (to.x1 - from.x1), from.x3 + s * (to.x3 - from.x3),
                        from.theta + s * (to.theta - from.theta)});
    }
    std::vector<Equilibrium> first{solver.solve(from)}, second{first[0]};
    int first_iterations = 0, second_iterations = 0;
    double worst = 0.0;
    for (int k = 1; k <= steps; ++k) {
      first.push_back(solver.solve(grasps[k], first[k - 1].control_points, grasps[k - 1]));
      second.push_back(k == 1 ? first[1]
                              : solver.solve(grasps[k], second[k - 1].control_points, grasps[k - 1],
                                             {second[k - 2].control_points, grasps[k - 2]}));
      ASSERT_TRUE(first[k].converged && second[k].converged) << count << " step " << k;
      EXPECT_EQ(first[k].stable, second[k].stable) << count << " step " << k;
      worst = std::max(worst,
                       (first[k].control_points - second[k].control_points).cwiseAbs().maxCoeff());
      first_iterations += first[k].iterations;
      second_iterations += second[k].iterations;
    }
    std::printf(
        "path n+1=%d: iterations first-order %d, second-order %d, largest difference %.1e L\n",
        count, first_iterations, second_iterations, worst / plate.length);
    EXPECT_LT(worst, 1e-7 * plate.length) << count;
    EXPECT_LT(second_iterations, first_iterations) << count;
  }
}

// Newton from a start whose Hessian is indefinite (the straight plate under end-shortening, a
// saddle) with a fallback start: the iteration is the one from the fallback, bit for bit.
TEST(Continuation, AnIndefiniteStartGivesWayToTheFallback) {
  const Plate plate = belt(16);
  const EquilibriumSolver solver(plate);
  const ElasticEnergy& energy = solver.energy();
  const Grasp shortened{0.45, 0.0, 0.0};
  ControlPoints straight(2, 16);
  for (int i = 0; i < 16; ++i) straight.col(i) << 0.45 * i / 15.0, 0.0;
  apply_grasp(plate, shortened, straight);
  Eigen::VectorXd gradient;
  Eigen::MatrixXd hessian;
  energy.evaluate(straight, &gradient, &hessian);
  ASSERT_NE(Eigen::LLT<Eigen::MatrixXd>(hessian).info(), Eigen::Success);
  MinimizerSettings settings;
  settings.max_iterations = 100;
  settings.gradient_tolerance = 1e-6 * plate.bending_stiffness() / (plate.length * plate.length);
  settings.step_tolerance = 1e-10 * plate.length;
  ControlPoints direct = solver.default_start(shortened);
  const MinimizerOutcome expected = newton_minimize(energy, settings, direct);
  ASSERT_TRUE(expected.converged);
  settings.fallback_start = [&] { return solver.default_start(shortened); };
  ControlPoints from_saddle = straight;
  const MinimizerOutcome outcome = newton_minimize(energy, settings, from_saddle);
  EXPECT_EQ(outcome.iterations, expected.iterations);
  EXPECT_TRUE(test::near(from_saddle, direct, 0.0));
}

// Newton's factor at the result, from which the planner's predictor steps on, is the stability
// test's factor of the Hessian there bit for bit, whether the iteration stopped after chord steps
// (on the Hessian it evaluated to judge the stop, factored with the test's shift) or not.
TEST(Continuation, TheFactorAtTheResultIsTheStabilityTestsFactor) {
  for (const int count : {8, 16, 24}) {
    const Plate plate = belt(count);
    const EquilibriumSolver solver(plate);
    const ElasticEnergy& energy = solver.energy();
    MinimizerSettings settings;
    settings.max_iterations = 100;
    settings.gradient_tolerance = 1e-8 * plate.bending_stiffness() / (plate.length * plate.length);
    settings.step_tolerance = 1e-9 * plate.length;
    for (const Grasp& grasp : {Grasp{0.4, 0.05, 0.5}, Grasp{0.45, 0.0, 0.0}}) {
      Equilibrium previous = solver.solve(grasp);
      Grasp at = grasp;
      for (int k = 0; k < 6; ++k) {
        const Grasp next = step_from(at, 1.0);
        ControlPoints points = solver.predicted_start(next, previous.control_points, at);
        apply_grasp(plate, next, points);
        const MinimizerOutcome outcome = newton_minimize(energy, settings, points);
        ASSERT_TRUE(outcome.converged && outcome.factor) << count << " step " << k;
        const StabilityFactor expected = stability_factor(outcome.hessian);
        ASSERT_TRUE(expected);
        EXPECT_TRUE(test::near(outcome.factor->matrixLLT(), expected->matrixLLT(), 0.0))
            << count << " step " << k;
        previous.control_points = points;
        at = next;
      }
    }
  }
}

// The planner's fast path (predictor, chord steps, derivatives remembered from the previous
// result) against plain Newton (a fresh Hessian at every iterate, nothing remembered: another
// solver) from the same equilibrium: the same equilibrium to the solver's tolerance and the
// same stability verdict, on a buckle, an S-shape and tilted ends, for small and large steps.
TEST(Continuation, ChordStepsGivePlainNewtonsEquilibriumAndVerdict) {
  for (const int count : {8, 16, 24}) {
    const Plate plate = belt(count);
    SolveOptions fast_options;
    fast_options.compute_min_eigenvalue = false;
    SolveOptions plain_options = fast_options;
    plain_options.chord_steps = false;
    const EquilibriumSolver fast(plate, fast_options), plain(plate, plain_options);
    const Grasp grasps[] = {{0.3, 0.0, 0.0}, {0.35, 0.1, 0.0}, {0.4, 0.05, 0.5}, {0.3, 0.15, 1.5}};
    for (const Grasp& grasp : grasps) {
      const Equilibrium from = fast.solve(grasp);
      ASSERT_TRUE(from.converged && from.stable) << count;
      for (const double scale : {1.0, 4.0}) {
        const Grasp next = step_from(grasp, scale);
        const Equilibrium a = fast.solve(next, from.control_points, grasp);
        const Equilibrium b = plain.solve(next, from.control_points, grasp);
        ASSERT_TRUE(a.converged && b.converged) << count;
        EXPECT_EQ(a.stable, b.stable) << count << " control points, grasp x1 " << grasp.x1;
        EXPECT_LT((a.control_points - b.control_points).cwiseAbs().maxCoeff(), 1e-7 * plate.length)
            << count << " control points, grasp x1 " << grasp.x1 << ", step x" << scale;
      }
    }
  }
}

// The derivatives remembered at a thread's recent results only save work: a continuation whose
// start is remembered (solved just before on this thread) and one on a new thread (nothing
// remembered) give the same result, bit for bit.
TEST(Continuation, RememberedDerivativesChangeNoResult) {
  const Plate plate = belt(16);
  const EquilibriumSolver solver(plate);
  const Grasp grasp{0.4, 0.05, 0.5}, next = step_from(grasp, 1.0);
  const Equilibrium from = solver.solve(grasp);
  const Equilibrium remembered = solver.solve(next, from.control_points, grasp);
  Equilibrium fresh;
  std::thread([&] { fresh = solver.solve(next, from.control_points, grasp); }).join();
  EXPECT_TRUE(test::near(remembered.control_points, fresh.control_points, 0.0));
  EXPECT_EQ(remembered.iterations, fresh.iterations);
  EXPECT_EQ(remembered.min_hessian_eigenvalue, fresh.min_hessian_eigenvalue);
}

}  // namespace
}  // namespace fprm
