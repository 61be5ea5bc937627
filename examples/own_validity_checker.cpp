// The planner against a world model of one's own instead of obstacle meshes: a plate above a
// floor (z = 0) and under a ceiling, given by planes. The planner only asks the validator about
// configurations (docs/library.md); it never knows which backend answers.
#include <algorithm>
#include <fprm/fprm.hpp>
#include <iostream>
#include <limits>

namespace {

/// Valid while every point of the plate's solid is between two horizontal planes; the margin is
/// the least distance to them, found on the plate's mesh (the mesh's chordal tolerance below the
/// true surface is subtracted, so the margin never overstates).
class BetweenPlanes final : public fprm::ConfigurationValidator {
 public:
  BetweenPlanes(const fprm::Plate& plate, double floor, double ceiling)
      : plate_(plate), floor_(floor), ceiling_(ceiling) {}

  std::string explain(const fprm::Configuration& c) const override {
    return margin_of(c.shape, c.pose) < 0 ? "through the floor or the ceiling" : "valid";
  }

 protected:
  std::size_t evaluate(const fprm::ControlPoints& shape, std::span<const fprm::Pose> poses,
                       double cap, bool stop_at_invalid,
                       std::vector<double>& margin) const override {
    std::size_t checked = 0;
    for (const fprm::Pose& pose : poses) {
      const double m = margin_of(shape, pose);
      margin[checked++] = m < 0 ? kInvalid : (cap > 0 ? std::min(m, cap) : m);
      if (m < 0 && stop_at_invalid) break;
    }
    return checked;
  }

 private:
  double margin_of(const fprm::ControlPoints& shape, const fprm::Pose& pose) const {
    const fprm::PlateMeshOptions options;
    const fprm::TriangleMesh mesh = fprm::transformed(
        fprm::triangulate_plate(fprm::BezierCurve(shape), plate_.width, options), pose);
    const double low = mesh.vertices.col(2).minCoeff(), high = mesh.vertices.col(2).maxCoeff();
    return std::min(low - floor_, ceiling_ - high) - plate_.thickness / 2 -
           options.chordal_tolerance;
  }

  fprm::Plate plate_;
  double floor_, ceiling_;
};

}  // namespace

int main() {
  const fprm::Plate plate{0.5, 0.06, 0.0005, *fprm::material_preset("spring_steel"), 16};
  // A 25 cm gap; the flat plate travels 20 cm and turns 0.3 rad while its ends are pushed 5 cm
  // together, so that it buckles by about 10 cm.
  const BetweenPlanes world(plate, 0.0, 0.25);
  const fprm::EquilibriumShapeSolver solver(plate);
  fprm::PlannerOptions options;
  options.seed = 1;
  options.workspace =
      Eigen::AlignedBox3d(Eigen::Vector3d(-0.5, -0.5, 0.0), Eigen::Vector3d(0.5, 0.5, 0.25));
  fprm::FlexiblePrm planner(plate, solver, world, options);
  const fprm::Configuration start{{0.5, 0.0, 0.0}, {{-0.2, 0.0, 0.12}, {0, 0, 0}}, {}};
  const fprm::Configuration goal{{0.45, 0.0, 0.0}, {{0.0, 0.0, 0.12}, {0, 0, 0.3}}, {}};
  planner.set_query(start, goal);
  const fprm::PlannerStatus status = planner.solve(fprm::TerminationCondition::after_seconds(60.0));
  std::cout << fprm::to_string(status) << ": " << planner.path().size() << " waypoints, "
            << planner.stats().nodes << " nodes, " << world.checks() << " configurations checked\n";
  return status == fprm::PlannerStatus::solved ? 0 : 1;
}
