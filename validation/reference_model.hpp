#pragma once
/// The high-resolution reference model (paper section 4's remark: "to determine precisely the
/// stress and strain … we would need … hundreds of points"): the discrete elastica of
/// validation/reference_energy.hpp with hundreds of segments, solved by sparse Newton with CHOLMOD.
/// It measures how accurate the Bézier model is for a given number of control points and gives
/// the precise strain and curvature of a grasped plate.

#include <Eigen/Core>

#include "fprm/mechanics/arc_length_resampling.hpp"
#include "fprm/mechanics/elastic_energy.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

struct ReferenceOptions {
  /// N, the number of segments (>= 2). The energy error is O(1/N^2): about 2e-5 relative at the
  /// default 400 for the study grasps of docs/mechanics.md.
  int segments = 400;
  /// Stop when the Newton decrement (the energy a full Newton step would still gain) is below
  /// this fraction of B/L, the energy scale of a plate bent to curvature ~1/L.
  double decrement_tolerance = 1e-13;
  /// Newton iterations: 1-20 for L/h <= 1e4, but a very slender plate follows its inextensible
  /// manifold in short steps (measured: ~150 at L/h = 5e4, ~400 at 2e5).
  int max_iterations = 1000;
};

struct ReferenceSolution {
  Eigen::Matrix2Xd nodes;      ///< 2 x (N+1): node j = (x1, x3) in metres, node 0 at the origin
  EnergyParts energy;          ///< bending and stretching energy, J
  double max_strain = 0.0;     ///< max |membrane strain| of a segment (paper eq. 1)
  double max_curvature = 0.0;  ///< max curvature at a node, 1/m (paper eq. 2)
  bool converged = false;
  bool stable = false;  ///< the Hessian at `nodes` is positive definite: a stable equilibrium
  int iterations = 0;
};

/// The stable equilibrium of the reference model for `grasp`, found by sparse Newton from
/// `start_curve` if given, else from the default start.
///
/// `start_curve`: any polyline (2 x K, K >= 2, column = (x1, x3)) from the origin to the grasp end,
/// e.g. a densely sampled Bézier equilibrium midline; it is resampled at uniform arc length into N
/// segments. The default start is an inextensible curve whose tangent angle is
/// theta s/L + a sin(pi s/L) + b sin(2 pi s/L), with a, b solved so that it ends at the grasp
/// (b starts positive: a compressed plate starts buckled towards +x3, the convention of the
/// Bézier solver); for grasps it cannot meet (end further than L) it is the cubic Hermite curve of
/// the grasp. Saddles are escaped towards +x3. Thread-safe (no shared state).
ReferenceSolution solve_reference(const Plate& plate, const Grasp& grasp,
                                  const ReferenceOptions& options = {},
                                  const Eigen::Matrix2Xd* start_curve = nullptr);

/// The default start of solve_reference: N+1 nodes from the origin to the grasp end.
Eigen::Matrix2Xd reference_default_start(const Plate& plate, const Grasp& grasp, int segments);

}  // namespace fprm
