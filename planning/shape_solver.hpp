#pragma once
/// The planner's view of the mechanics: equilibrium shapes for grasps, through a small abstract
/// interface so that the planner never depends on which solver answers (like OMPL's
/// StateValidityChecker).

#include <atomic>
#include <cstdint>
#include <limits>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/earlier_shape.hpp"
#include "fprm/mechanics/grasp.hpp"

namespace fprm {

/// An equilibrium shape and whether the planner may use it.
struct ShapeResult {
  ControlPoints shape;      ///< 2 x (n+1) control points in the plate frame
  bool admissible = false;  ///< converged, stable, and within the elastic limits (paper 3.1)
  /// m: lower bound of the distance between parts of the midline that are not neighbours
  /// (ElasticCheck::self_distance); +infinity when the implementation does not compute it.
  double self_distance = std::numeric_limits<double>::infinity();
};

/// Computes the equilibrium of the plate for a grasp (paper section 2.5). Implementations must be
/// deterministic and safe to call concurrently from several threads. Every call is counted.
class ShapeSolver {
 public:
  virtual ~ShapeSolver() = default;

  /// Equilibrium from the implementation's documented default initial shape.
  ShapeResult solve(const Grasp& grasp) const;
  /// Equilibrium reached from `warm_start` (2 x (n+1)): the branch the plate is on when the grasp
  /// moves there quasi-statically from a nearby grasp with that shape.
  ShapeResult solve(const Grasp& grasp, const ControlPoints& warm_start) const;
  /// The same continuation when `warm_start` is known to be the equilibrium of `warm_grasp`: the
  /// same branch and shape as solve(grasp, warm_start), within the solver's tolerance, but an
  /// implementation may use the grasp step to predict the new shape (EquilibriumShapeSolver does:
  /// predictor–corrector continuation).
  ShapeResult solve(const Grasp& grasp, const ControlPoints& warm_start,
                    const Grasp& warm_grasp) const;
  /// The same continuation along a straight grasp path whose equilibrium before `warm_start` is
  /// `earlier`: the same branch and shape, within the solver's tolerance, but an implementation
  /// may extrapolate to second order (EquilibriumShapeSolver does).
  ShapeResult solve(const Grasp& grasp, const ControlPoints& warm_start, const Grasp& warm_grasp,
                    const EarlierShape& earlier) const;

  /// Whether continuing from `warm_start`, the equilibrium of `warm_grasp`, to `grasp` ends at
  /// a stable equilibrium within `tolerance` (largest control-point distance, m) of `expected`:
  /// the branch test of a grasp step taken backwards. Counted as a solve. The default solves
  /// and compares; an implementation may skip what the answer does not need (the elastic
  /// limits: `expected` is already known to be admissible).
  bool continues_to(const Grasp& grasp, const ControlPoints& warm_start, const Grasp& warm_grasp,
                    const ControlPoints& expected, double tolerance) const;

  /// Whether every blend (1 - s) a + s b, s in [0, 1], of two admissible shapes stays within
  /// the solver's limits: the shape the plate is taken to have between two waypoints
  /// (docs/path-format.md, "Elastic limits along a step"). Not a solve, not counted. The
  /// default, for a solver without limits beyond its equilibria's admissibility: true.
  virtual bool blend_admissible(const ControlPoints& a, const ControlPoints& b) const;

  /// J: the elastic energy of `shape`, an equilibrium this solver gave (what path smoothing
  /// weighs motion by). The default, for a solver that knows no energy: 0.
  virtual double shape_energy(const ControlPoints& shape) const;

  /// Number of solves so far (thread-safe).
  std::uint64_t solves() const { return solves_.load(std::memory_order_relaxed); }

 protected:
  /// `warm_start` is null for a cold solve.
  virtual ShapeResult compute(const Grasp& grasp, const ControlPoints* warm_start) const = 0;
  /// Continuation from the equilibrium `warm_start` of `warm_grasp`, with the path's earlier
  /// equilibrium or null; the default ignores warm_grasp and earlier (the plain warm start,
  /// compute(grasp, &warm_start)).
  virtual ShapeResult compute_continued(const Grasp& grasp, const ControlPoints& warm_start,
                                        const Grasp& warm_grasp, const EarlierShape* earlier) const;
  /// continues_to() without the count; the default is compute_continued() and the comparison.
  virtual bool compute_continues_to(const Grasp& grasp, const ControlPoints& warm_start,
                                    const Grasp& warm_grasp, const ControlPoints& expected,
                                    double tolerance) const;

 private:
  mutable std::atomic<std::uint64_t> solves_{0};
};

}  // namespace fprm
