#pragma once
// The gradient and Hessian at the last few equilibria each thread solved (internal header, not
// installed): a continuation step starts from one of them (the planner steps on from the
// previous result, and its branch test starts from the one just solved), so its predictor
// finds them here instead of evaluating them again (docs/mechanics.md, "Continuation").

#include <Eigen/Core>
#include <cstdint>

#include "fprm/geometry/bezier_curve.hpp"

namespace fprm {

/// A solver's identity for the memo: equal for copies of one solver (same energy), distinct
/// for every construction.
std::uint64_t new_solver_identity();

/// Remembers (on this thread) the gradient and the Hessian of solver `solver`'s energy at
/// `points`, as that solver's energy evaluated them there; the least recently used of 4
/// entries gives way.
void remember_equilibrium(std::uint64_t solver, const ControlPoints& points,
                          const Eigen::VectorXd& gradient, const Eigen::MatrixXd& hessian);

/// The gradient and Hessian remembered on this thread for exactly these control points (every
/// coordinate equal) and this solver, or false. A hit is bit for bit what an evaluation there
/// would give, so results never depend on it.
bool recall_equilibrium(std::uint64_t solver, const ControlPoints& points,
                        Eigen::VectorXd& gradient, Eigen::MatrixXd& hessian);

}  // namespace fprm
