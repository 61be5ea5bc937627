// The default quadrature (mechanics/equilibrium.hpp, default_gauss_points) is converged on the
// tightest shapes the planner may use: equilibria bent up to the curvature limit.

#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/equilibrium.hpp"

namespace fprm {
namespace {

// The plate of meshes/box/scene.json: thin aluminium, 16 control points.
Plate box_plate(int control_points = 16) {
  return Plate{0.6, 0.08, 0.0003, *material_preset("aluminum"), control_points};
}

double largest_move(const ControlPoints& a, const ControlPoints& b) {
  return (a - b).colwise().norm().maxCoeff();
}

double largest_midline_move(const ControlPoints& a, const ControlPoints& b) {
  const BezierCurve ca(a), cb(b);
  double largest = 0.0;
  for (int j = 0; j <= 1000; ++j)
    largest = std::max(largest, (ca.evaluate(j / 1000.0) - cb.evaluate(j / 1000.0)).norm());
  return largest;
}

struct TightShape {
  const char* name;
  Grasp grasp;
};

// The box scene's goal (a U: a half circle, chi = 5.2 1/m), a hairpin with long legs
// (chi = 25.8 1/m, 97 % of the limit 26.7 1/m) and an S-bend (chi = 19.2 1/m). With the composite
// rule used before (4 Gauss points on 2 (n+1) = 32 spans) the last two moved by 6.6e-4 L and
// 3.6e-3 L when re-minimized with a converged rule (the path validator fails a waypoint at
// 1e-3 L); the box goal by 3e-8 L.
const TightShape kTightShapes[] = {
    {"box goal U", {0.0, 0.382, 3.1416}},
    {"hairpin U", {0.45, 0.05, std::numbers::pi}},
    {"S-bend", {0.10, 0.20, 0.0}},
};

// The solver's default minimum against the minimum of a rule with 16 times its nodes (the
// default rule on each of 16 equal spans), re-minimized from it as the path validator does, and
// against the validator's rule (twice the default points, all nodes different). Measured with
// the default rule: at most 2e-10 L (control points). The tolerance 1e-6 L is 1/1000 of the
// validator's 1e-3 L; the composite rule used before misses it by up to 4400x.
TEST(DefaultQuadrature, TightBendsAgreeWithAFineRuleToAMillionthOfTheLength) {
  for (const int count : {16, 18}) {
    const Plate plate = box_plate(count);
    const EquilibriumSolver solver(plate);
    // The fine solves stop 1000x tighter than the default, so that they move off a point that
    // is only a minimum of the default rule to the default tolerance.
    SolveOptions fine_options, validator_options;
    fine_options.gauss_spans = 16;
    fine_options.gradient_tolerance = validator_options.gradient_tolerance = 1e-11;
    fine_options.step_tolerance = validator_options.step_tolerance = 1e-12;
    validator_options.gauss_points = 2 * default_gauss_points(count);
    const EquilibriumSolver fine(plate, fine_options), validator(plate, validator_options);
    ASSERT_EQ(fine.energy().quadrature_nodes(), 16 * solver.energy().quadrature_nodes());
    for (const TightShape& shape : kTightShapes) {
      const Equilibrium e = solver.solve(shape.grasp);
      ASSERT_TRUE(e.converged && e.stable) << shape.name;
      const ElasticCheck limits = check_elastic_limits(plate, shape.grasp, e.control_points);
      EXPECT_TRUE(limits.admissible) << shape.name << ": " << limits.reason;
      const Equilibrium f = fine.solve(shape.grasp, e.control_points);
      const Equilibrium v = validator.solve(shape.grasp, e.control_points);
      ASSERT_TRUE(f.converged && f.stable && v.converged && v.stable) << shape.name;
      const double move = largest_move(f.control_points, e.control_points);
      std::printf(
          "%d points, %s: chi %.2f of %.2f 1/m; fine rule moves the control points by "
          "%.2e L (midline %.2e L), the validator's rule by %.2e L\n",
          count, shape.name, limits.max_curvature, limits.curvature_limit, move / plate.length,
          largest_midline_move(f.control_points, e.control_points) / plate.length,
          largest_move(v.control_points, e.control_points) / plate.length);
      EXPECT_LT(move, 1e-6 * plate.length) << count << " points, " << shape.name;
      EXPECT_LT(largest_move(v.control_points, e.control_points), 1e-6 * plate.length)
          << count << " points, " << shape.name;
      EXPECT_NEAR(e.energy.total(), f.energy.total(), 1e-9 * f.energy.total()) << shape.name;
    }
  }
}

}  // namespace
}  // namespace fprm
