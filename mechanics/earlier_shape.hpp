#pragma once
/// What a continuation along a straight grasp path may know besides the equilibrium it starts
/// from: the equilibrium one step before (docs/mechanics.md, "Solving fast along grasp paths").

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/grasp.hpp"

namespace fprm {

/// The equilibrium shape (2 x (n+1)) of `grasp`, an earlier grasp on the same straight grasp
/// path as the warm start and the new grasp, and on the same branch. Both refer to the caller's
/// objects, which must outlive the solve.
struct EarlierShape {
  const ControlPoints& shape;
  const Grasp& grasp;
};

}  // namespace fprm
