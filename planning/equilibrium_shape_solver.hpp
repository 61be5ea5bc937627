#pragma once
/// ShapeSolver backed by the mechanics module: EquilibriumSolver (section 2.5) plus the elastic
/// limits check (section 3.1).

#include "fprm/mechanics/equilibrium.hpp"
#include "fprm/planning/shape_solver.hpp"

namespace fprm {

/// Admissible = the solve converged, the Hessian is positive definite (a stable minimum, so the
/// plate can rest there quasi-statically), and check_elastic_limits() accepts the shape. The
/// solver runs with SolveOptions::compute_min_eigenvalue = false whatever `options` says (the
/// Cholesky stability test; no eigenvalue is reported).
/// Thread-safe (EquilibriumSolver's const methods are).
class EquilibriumShapeSolver final : public ShapeSolver {
 public:
  /// Throws InputError for an invalid plate (see EquilibriumSolver).
  explicit EquilibriumShapeSolver(const Plate& plate, SolveOptions options = {});

  const EquilibriumSolver& solver() const { return solver_; }

  /// elastic_limits_along_blend() of the plate: strain and curvature bounded over the blend.
  bool blend_admissible(const ControlPoints& a, const ControlPoints& b) const override;
  /// ElasticEnergy of the solver's rule.
  double shape_energy(const ControlPoints& shape) const override;

 protected:
  ShapeResult compute(const Grasp& grasp, const ControlPoints* warm_start) const override;
  /// Predictor–corrector continuation: EquilibriumSolver::solve(grasp, warm_start, warm_grasp).
  ShapeResult compute_continued(const Grasp& grasp, const ControlPoints& warm_start,
                                const Grasp& warm_grasp,
                                const EarlierShape* earlier) const override;
  /// Converged, stable and within the tolerance; the elastic limits and self-contact are not
  /// checked (they are the expected shape's, already admissible, to within the tolerance).
  bool compute_continues_to(const Grasp& grasp, const ControlPoints& warm_start,
                            const Grasp& warm_grasp, const ControlPoints& expected,
                            double tolerance) const override;

 private:
  // The ShapeResult of a solved equilibrium: its shape, admissible as the class comment says.
  ShapeResult judged(const Grasp& grasp, Equilibrium equilibrium) const;

  EquilibriumSolver solver_;
};

}  // namespace fprm
