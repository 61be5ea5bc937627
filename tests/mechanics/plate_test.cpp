#include "fprm/mechanics/plate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "fprm/geometry/input_error.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

Plate spring_steel_belt() { return Plate{0.5, 0.06, 0.0005, *material_preset("spring_steel"), 8}; }

TEST(Plate, StiffnessesAndCurvatureLimitFollowTheirFormulas) {
  const Plate plate = spring_steel_belt();
  const double nu2 = 1.0 - 0.29 * 0.29;
  EXPECT_NEAR(plate.bending_stiffness(), 200e9 * 1.25e-10 * 0.06 / (12 * nu2), 1e-12);
  EXPECT_NEAR(plate.stretching_stiffness(), 200e9 * 0.0005 * 0.06 / nu2, 1e-3);
  EXPECT_DOUBLE_EQ(plate.curvature_limit(), 2 * 6e-3 / 0.0005);
  EXPECT_EQ(plate.free_coordinates(), 8);
}

TEST(Plate, PresetsAreKnownAndAluminiumIsInGigapascals) {
  ASSERT_TRUE(material_preset("aluminum").has_value());
  EXPECT_GT(material_preset("aluminum")->youngs_modulus, 50e9);
  EXPECT_EQ(material_preset("aluminium")->name, "aluminum");
  EXPECT_FALSE(material_preset("unobtainium").has_value());
}

TEST(Plate, ValidationNamesTheField) {
  const auto field_of = [](Plate plate) -> std::string {
    try {
      validate(plate);
    } catch (const InputError& error) {
      return error.field();
    }
    return "";
  };
  Plate plate = spring_steel_belt();
  EXPECT_EQ(field_of(plate), "");
  plate.length = -1.0;
  EXPECT_EQ(field_of(plate), "length");
  plate = spring_steel_belt();
  plate.thickness = 0.6;
  EXPECT_EQ(field_of(plate), "thickness");
  plate = spring_steel_belt();
  plate.material.poisson_ratio = 0.5;
  EXPECT_EQ(field_of(plate), "poisson_ratio");
  plate = spring_steel_belt();
  plate.width = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_of(plate), "width");
  plate = spring_steel_belt();
  plate.control_points = 4;
  EXPECT_EQ(field_of(plate), "control_points");
}

TEST(Grasp, FixesTheFourControlPointsOfThePaper) {
  const Plate plate = spring_steel_belt();
  ControlPoints points = ControlPoints::Zero(2, 8);
  const Grasp grasp{0.4, 0.05, 0.5};
  apply_grasp(plate, grasp, points);
  const double step = 0.5 / 7;
  EXPECT_TRUE(test::near(points.col(0), Eigen::Vector2d(0, 0), 0.0));
  EXPECT_TRUE(test::near(points.col(1), Eigen::Vector2d(step, 0), 1e-15));
  EXPECT_TRUE(test::near(points.col(6),
                         Eigen::Vector2d(0.4 - step * std::cos(0.5), 0.05 - step * std::sin(0.5)),
                         1e-15));
  EXPECT_TRUE(test::near(points.col(7), Eigen::Vector2d(0.4, 0.05), 0.0));
  EXPECT_TRUE(grasp_reachable(plate, grasp));
  EXPECT_FALSE(grasp_reachable(plate, Grasp{0.45, 0.3, 0.0}));
}

}  // namespace
}  // namespace fprm
