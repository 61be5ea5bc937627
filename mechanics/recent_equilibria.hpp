#pragma once
// The gradient and the stability test's Cholesky factor at the last few equilibria each thread
// solved (internal header, not installed): a continuation step starts from one of them (the
// planner steps on from the previous result, and its branch test starts from the one just
// solved), so its predictor finds them here instead of evaluating and factoring again
// (docs/mechanics.md, "Solving fast along grasp paths").

#include <Eigen/Core>
#include <cstdint>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/stability_factor.hpp"

namespace fprm {

/// A solver's identity for the memo: equal for copies of one solver (same energy), distinct
/// for every construction.
std::uint64_t new_solver_identity();

/// Remembers (on this thread) the gradient of solver `solver`'s energy at `points` and the
/// stability factor of its Hessian there, as that solver computed them; the least recently used
/// of 4 entries gives way.
void remember_equilibrium(std::uint64_t solver, const ControlPoints& points,
                          const Eigen::VectorXd& gradient, const StabilityFactor& factor);

/// The gradient and factor remembered on this thread for exactly these control points (every
/// coordinate equal) and this solver, or false. A hit is bit for bit what computing them there
/// would give, so results never depend on it.
bool recall_equilibrium(std::uint64_t solver, const ControlPoints& points,
                        Eigen::VectorXd& gradient, StabilityFactor& factor);

}  // namespace fprm
