#include "fprm/mechanics/elastic_limits_along_blend.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fprm/mechanics/equilibrium.hpp"

namespace fprm {
namespace {

Plate belt() { return Plate{0.5, 0.06, 0.0005, *material_preset("spring_steel"), 16}; }

// Equilibria of the belt continued along a grasp path that bends it into a tight arc and
// tilts its ends: strain and curvature vary along the way.
std::vector<ControlPoints> continued_shapes(const Plate& plate, int steps) {
  const EquilibriumSolver solver(plate);
  const Grasp from{0.48, 0.0, 0.0}, to{0.3, 0.06, 1.2};
  std::vector<ControlPoints> shapes;
  Equilibrium e = solver.solve(from);
  for (int k = 0; k <= steps; ++k) {
    const double s = double(k) / steps;
    const Grasp grasp{from.x1 + s * (to.x1 - from.x1), from.x3 + s * (to.x3 - from.x3),
                      from.theta + s * (to.theta - from.theta)};
    e = solver.solve(grasp, e.control_points);
    EXPECT_TRUE(e.converged && e.stable) << k;
    shapes.push_back(e.control_points);
  }
  return shapes;
}

TEST(ElasticLimitsAlongBlend, StepToItselfGivesTheWaypointValues) {
  const Plate plate = belt();
  for (const ControlPoints& shape : continued_shapes(plate, 4)) {
    const ElasticCheck at = check_elastic_limits(plate, Grasp{0.3, 0.0, 0.0}, shape);
    const BlendElasticBound along = elastic_limits_along_blend(plate, shape, shape);
    EXPECT_NEAR(along.max_strain, at.max_strain, 1e-12);
    EXPECT_NEAR(along.max_curvature, at.max_curvature, 1e-9 * at.max_curvature);
    EXPECT_EQ(along.curvature_limit, at.curvature_limit);
  }
}

TEST(ElasticLimitsAlongBlend, BoundsEveryDenselySampledBlend) {
  // Near and far pairs: the bound holds for any two shapes, and is tight for near ones.
  const Plate plate = belt();
  const std::vector<ControlPoints> shapes = continued_shapes(plate, 40);
  for (std::size_t gap : {1u, 8u, 40u}) {
    for (std::size_t i = 0; i + gap < shapes.size(); i += gap) {
      const ControlPoints& a = shapes[i];
      const ControlPoints& b = shapes[i + gap];
      const BlendElasticBound bound = elastic_limits_along_blend(plate, a, b);
      double strain = 0.0, curvature = 0.0, ends = 0.0;
      for (int k = 0; k <= 64; ++k) {
        const double s = k / 64.0;
        const ControlPoints blend = (1.0 - s) * a + s * b;
        const ElasticCheck check = check_elastic_limits(plate, Grasp{0.3, 0.0, 0.0}, blend);
        strain = std::max(strain, check.max_strain);
        curvature = std::max(curvature, check.max_curvature);
        if (k == 0 || k == 64) ends = std::max(ends, check.max_curvature);
      }
      EXPECT_GE(bound.max_strain, strain * (1.0 - 1e-12)) << i << " " << gap;
      EXPECT_GE(bound.max_curvature, curvature * (1.0 - 1e-12)) << i << " " << gap;
      if (gap == 1) {
        EXPECT_LT(bound.max_curvature, 1.02 * ends) << i;
      }
    }
  }
}

TEST(ElasticLimitsAlongBlend, CuspOnTheWayIsOutsideTheLimitsThoughBothEndsAreStraight) {
  // Two straight, unstretched quadratic "plates" pointing opposite ways: the blend's tangent
  // L (1 - 2 s) vanishes at s = 1/2 (a cusp), and its speed ranges over [0, L].
  Plate plate = belt();
  plate.length = 1.0;
  ControlPoints a(2, 3), b(2, 3);
  a << 0.0, 0.5, 1.0, 0.0, 0.0, 0.0;
  b << 0.0, -0.5, -1.0, 0.0, 0.0, 0.0;
  EXPECT_TRUE(elastic_limits_along_blend(plate, a, a).within);
  EXPECT_TRUE(elastic_limits_along_blend(plate, b, b).within);
  const BlendElasticBound bound = elastic_limits_along_blend(plate, a, b);
  EXPECT_FALSE(bound.within);
  EXPECT_NEAR(bound.max_strain, 1.0, 1e-12);  // zero speed: strain 1
}

TEST(ElasticLimitsAlongBlend, RefusesShapesOfDifferentCounts) {
  const Plate plate = belt();
  EXPECT_THROW(
      elastic_limits_along_blend(plate, ControlPoints::Zero(2, 4), ControlPoints::Zero(2, 5)),
      std::invalid_argument);
}

}  // namespace
}  // namespace fprm
