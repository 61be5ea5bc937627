#pragma once
/// ShapeSolver backed by the exact elastica (docs/mechanics.md, "Choosing the model"): shooting
/// with the stability test by conjugate points, the elastic limits of check_elastica_limits, and
/// shapes as polylines of one vertex count per plate (elastica_shape.hpp).

#include <cstdint>
#include <mutex>
#include <optional>
#include <unordered_map>

#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/wrench_sampler.hpp"
#include "fprm/planning/configuration.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm {

/// Admissible = the shooting converged, there is no conjugate point (stable), the midline does
/// not cross itself, check_elastica_limits accepts it and its polyline keeps the thickness from
/// itself (shape_self_distance). Every shape has elastica_shape_segments(plate,
/// chordal_tolerance) segments. Thread-safe.
class ElasticaShapeSolver final : public ShapeSolver {
 public:
  /// `chordal_tolerance` (m): how far a shape's polyline may be from its elastica, the plate
  /// mesh's tolerance (PlateMeshOptions). Throws InputError for an invalid plate or tolerance.
  ElasticaShapeSolver(const Plate& plate, double chordal_tolerance);

  const ElasticaSolver& solver() const { return solver_; }
  int segments() const { return segments_; }

  /// elastica_limits_along_blend() of the plate.
  bool blend_admissible(const ControlPoints& a, const ControlPoints& b) const override;
  /// polyline_bending_energy of the shape.
  double shape_energy(const ControlPoints& shape) const override;

  /// The start curvature and force of the equilibrium this solver gave `shape` as an admissible
  /// result, or none. Near a bifurcation equilibria of another stability lie within the path
  /// file's tolerance of a shape, so what a path file stores to re-solve a waypoint must be the
  /// planner's own wrench, not one fitted to the polyline afterwards.
  std::optional<StartWrench> start_of(const ControlPoints& shape) const;
  /// Makes start_of(shape) give `start`: for the nodes of a roadmap read from a file, solved by
  /// an earlier run.
  void remember(const ControlPoints& shape, const StartWrench& start) const;

 protected:
  /// Cold: ElasticaSolver::solve(grasp). Warm: shooting from `warm_start` taken as a midline
  /// polyline (a shape, or any curve sampled from the first edge to the second), as
  /// continued_elastica takes it.
  ShapeResult compute(const Grasp& grasp, const ControlPoints* warm_start) const override;

 private:
  ShapeResult judged(const ElasticaSolution& solution) const;

  int segments_;
  ElasticaSolver solver_;
  // The wrenches of the admissible results, by a hash of the shape's coordinates. Only read by
  // start_of, so planning never depends on it.
  mutable std::mutex starts_mutex_;
  mutable std::unordered_map<std::uint64_t, StartWrench> starts_;
};

/// The start wrench (ElasticaShapeSolver::start_of) of every configuration of a path `solver`
/// planned, a NaN curvature where it has none: what the path file stores for each waypoint.
std::vector<StartWrench> planned_starts(const ElasticaShapeSolver& solver,
                                        const std::vector<Configuration>& path);

}  // namespace fprm
