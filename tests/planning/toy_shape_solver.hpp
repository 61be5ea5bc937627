#pragma once
// A hand-computable stand-in for the equilibrium solver, for planner tests: two branches (bowed
// to the left or right of the chord), continuous in the grasp on each, with a fold where the
// left branch ends (theta > kFoldTheta) so a warm-started solve there snaps to the other one.

#include <cmath>
#include <numbers>

#include "fprm/mechanics/grasp.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm::test {

inline Plate test_plate() {
  Plate plate;
  plate.length = 0.4;
  plate.width = 0.06;
  plate.thickness = 5e-4;
  plate.material = *material_preset("spring_steel");
  plate.control_points = 8;
  return plate;
}

class ToyShapeSolver final : public ShapeSolver {
 public:
  static constexpr double kFoldTheta = 0.6;    // rad: the left branch exists below this angle
  static constexpr double kMaxTheta = 1.2;     // rad: beyond, "exceeds the elastic limits"
  static constexpr double kMinChord = 0.35;    // of L: tighter bends "exceed the limits"
  static constexpr double kBowPerSlack = 0.5;  // bow amplitude = this * sqrt(L * (L - chord))

  explicit ToyShapeSolver(const Plate& plate) : plate_(plate) {}

  /// +1 for the left (x3-positive side of the chord) branch, -1 for the right one.
  static double branch_of(const ControlPoints& shape) {
    const Eigen::Vector2d a = shape.col(1), b = shape.col(shape.cols() - 2);
    const Eigen::Vector2d chord = b - a;
    const Eigen::Vector2d middle = shape.col(shape.cols() / 2) - a;
    return chord.x() * middle.y() - chord.y() * middle.x() >= 0.0 ? 1.0 : -1.0;
  }

  ControlPoints shape(const Grasp& grasp, double branch) const {
    const int n = plate_.degree();
    ControlPoints p(2, n + 1);
    apply_grasp(plate_, grasp, p);
    const double L = plate_.length;
    const double slack = std::max(0.0, L - std::hypot(grasp.x1, grasp.x3));
    const double bow = branch * kBowPerSlack * std::sqrt(L * slack);
    const Eigen::Vector2d a = p.col(1), b = p.col(n - 1);
    Eigen::Vector2d normal(-(b - a).y(), (b - a).x());
    normal /= std::max(normal.norm(), 1e-12);
    for (int i = 2; i <= n - 2; ++i) {
      const double t = double(i - 1) / double(n - 2);
      p.col(i) = (1.0 - t) * a + t * b + bow * std::sin(std::numbers::pi * t) * normal;
    }
    return p;
  }

 protected:
  ShapeResult compute(const Grasp& grasp, const ControlPoints* warm_start) const override {
    double branch = warm_start ? branch_of(*warm_start) : 1.0;
    if (branch > 0.0 && grasp.theta > kFoldTheta) branch = -1.0;
    if (branch < 0.0 && grasp.theta < -kFoldTheta) branch = 1.0;
    ShapeResult result;
    result.shape = shape(grasp, branch);
    const double chord = std::hypot(grasp.x1, grasp.x3);
    result.admissible = grasp_reachable(plate_, grasp) && chord >= kMinChord * plate_.length &&
                        grasp.x1 > 0.0 && std::abs(grasp.theta) <= kMaxTheta;
    return result;
  }

 private:
  Plate plate_;
};

}  // namespace fprm::test
