#pragma once
/// One equilibrium of a plate under a grasp with its verdict, as `fprm solve` reports it
/// (docs/commands.md "solve"; the model is docs/mechanics.md).

#include <optional>
#include <string>

#include "fprm/io/plate_file.hpp"
#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/equilibrium.hpp"

namespace fprm {

/// What solve_plate found. Plain value.
struct PlateSolution {
  Equilibrium equilibrium;
  /// The elastic-limit check; admissible only for a converged, stable equilibrium within the
  /// limits (otherwise `reason` says which of these failed).
  ElasticCheck check;
  /// Non-empty when the Bézier model is too coarse for the plate (membrane locking): the shape,
  /// strain and curvature are then not trustworthy.
  std::string warning;
  /// The energy quadrature used, in words (e.g. "Gauss-Legendre, 48 points").
  std::string quadrature;
  bool converged_and_stable() const { return equilibrium.converged && equilibrium.stable; }
};

/// Solves `spec.plate` under `grasp` from the default start (the straight or arc-shaped curve
/// through the grasp) with `options`. Thread-safe; the work is proportional to the iterations.
PlateSolution solve_plate(const PlateSpec& spec, const Grasp& grasp,
                          const SolveOptions& options = {});

/// An equilibrium of the plate's model (Plate::model) and its elastic-limit check, for callers
/// that need a shape. Plain value.
struct SolvedShape {
  /// The Bézier model's equilibrium. For the elastica: its energy (all bending), convergence,
  /// stability and shooting iterations, with `control_points` the least-squares Bézier fit of
  /// its midline (bezier_start, the Bézier model's start from it; EquilibriumSolver's
  /// default_start when the shooting did not converge), no Hessian
  /// (min_hessian_eigenvalue and gradient_norm NaN).
  Equilibrium equilibrium;
  ElasticCheck elastic;
  /// The exact elastica's equilibrium when the plate's model is the elastica: its nodes, not the
  /// fit, are the shape (plate_mesh).
  std::optional<ElasticaSolution> elastica;
};

/// The equilibrium of `plate.model` for `grasp` — from `warm_start` when given (2 x (n+1) control
/// points), else from the model's default start (EquilibriumSolver::solve(grasp),
/// ElasticaSolver::solve(grasp)) — and its check (check_elastic_limits, check_elastica_limits).
/// A solve that found no stable equilibrium is returned as it is (equilibrium.converged and
/// .stable say so; the check then only measures). Thread-safe.
SolvedShape solve_model_shape(const Plate& plate, const Grasp& grasp,
                              const ControlPoints* warm_start = nullptr);

/// `check`, or, when `result` is not a converged stable equilibrium, `check` not admissible with
/// the reason "no stable equilibrium found (...)": the verdict of `fprm solve`.
ElasticCheck stability_verdict(const Equilibrium& result, ElasticCheck check);

/// solve_model_shape, throwing std::runtime_error if the solver did not converge.
SolvedShape solve_shape(const Plate& plate, const Grasp& grasp,
                        const ControlPoints* warm_start = nullptr);

}  // namespace fprm
