#pragma once
/// One equilibrium of a plate under a grasp with its verdict, as `fprm solve` reports it
/// (docs/commands.md "solve"; the model is docs/mechanics.md).

#include <string>

#include "fprm/io/plate_file.hpp"
#include "fprm/mechanics/elastic_limits.hpp"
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

/// The equilibrium for `grasp` — from `warm_start` when given (2 x (n+1) control points), else
/// from the solver's default start — and its elastic-limit check, for callers that need a shape;
/// throws std::runtime_error if the solver did not converge.
struct SolvedShape {
  Equilibrium equilibrium;
  ElasticCheck elastic;
};
SolvedShape solve_shape(const Plate& plate, const Grasp& grasp,
                        const ControlPoints* warm_start = nullptr);

}  // namespace fprm
