#pragma once
/// Equilibrium shapes of the grasped plate (paper section 2.5): stable minima of the elastic
/// energy over the free control points.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/earlier_shape.hpp"
#include "fprm/mechanics/elastic_energy.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// Minimization method. `newton` (default): modified Newton with backtracking line search and a
/// negative-curvature escape from saddles. `conjugate_gradient`: the paper's method,
/// Polak–Ribière+ nonlinear CG with a Wolfe line search, kept to compare against.
enum class Minimizer { newton, conjugate_gradient };

/// Quadrature of the energy integrals (eqs. 4–5). `gauss_legendre` (default): one Gauss–Legendre
/// rule over the whole of u with default_gauss_points(n+1) nodes, converged (see there) with 1/4
/// of Simpson's nodes. `simpson`: composite Simpson, the paper's rule (section 2.5).
enum class Quadrature { simpson, gauss_legendre };

/// Solver options; every default is documented here.
struct SolveOptions {
  Minimizer method = Minimizer::newton;
  Quadrature quadrature = Quadrature::gauss_legendre;
  /// Even number of Simpson intervals; 0 (default) picks default_simpson_intervals(n+1). A
  /// positive value selects Simpson whatever `quadrature` says.
  int simpson_intervals = 0;
  /// Gauss–Legendre (quadrature = gauss_legendre): number of equal spans of u; 0 (default) or 1
  /// is one span. A composite rule (gauss_spans > 1) is only for comparisons: uniform spans put
  /// too few nodes near the ends (see default_gauss_points).
  int gauss_spans = 0;
  /// Gauss–Legendre points on each span, 1 .. kMaxGaussPoints; 0 (default) picks
  /// default_gauss_points(n+1).
  int gauss_points = 0;
  /// Iteration cap; 0 (default) is 200 for Newton and 200000 for CG.
  int max_iterations = 0;
  /// Stop when max_k |dU/dq_k| <= gradient_tolerance * B / L^2 (B = bending stiffness of the
  /// whole width, so B/L^2 is the force scale of bending; the Euler load is 4 pi^2 B / L^2).
  double gradient_tolerance = 1e-8;
  /// Newton also stops when its step moves no free coordinate by more than step_tolerance * L
  /// at a positive-definite Hessian (the step is then the distance to the minimum, to first
  /// order); this is what ends the iteration once the gradient sits at its roundoff floor.
  double step_tolerance = 1e-9;
  /// true (default): Equilibrium::min_hessian_eigenvalue is computed (an eigendecomposition,
  /// as costly as 0.2–0.4 Hessian evaluations) and `stable` means it exceeds kEigenvalueFloor
  /// (1e-14) times the largest |eigenvalue|. false: min_hessian_eigenvalue is NaN and `stable`
  /// means the Cholesky factorization of H - 1e-14 trace(H) I succeeds, a slightly stricter
  /// test (trace(H) >= the largest eigenvalue of a positive-definite H) at 1/7–1/9 of the cost.
  /// The planner's EquilibriumShapeSolver uses false.
  bool compute_min_eigenvalue = true;
  /// Newton only. true (default): after a short step the Hessian is kept for the next ones
  /// while they contract (chord steps, a gradient evaluation each: ~1/5 of a gradient and
  /// Hessian at 16 control points). false: plain Newton, a fresh Hessian at every iterate, the
  /// reference the chord steps are tested against. Either way the result is judged (`stable`,
  /// and the last step of the stopping rule) by the Hessian at the result itself.
  bool chord_steps = true;
};

/// The Simpson rule used for Quadrature::simpson when SolveOptions::simpson_intervals is 0:
/// 12 (n+1) intervals, at least 64. Measured on the spring-steel belt (L = 0.5, h = 0.5 mm) for
/// 8..24 control points over arcs, S-shapes, end-shortening and U-turns: the minimum then moves
/// by < 1e-6 L and its energy by < 1e-7 relative against Simpson with 1024 intervals.
int default_simpson_intervals(int control_points);

/// Number of Gauss–Legendre points of the default rule (one span over u in [0, 1]) when
/// SolveOptions::gauss_points is 0: 3 (n+1). Why it is converged: at an equilibrium of a thin
/// plate |t| stays within ~1e-4 of L, so the integrands are polynomials in u up to factors
/// 1 + O(eps): chi^2 |t|^6 = (t × t')^2 has degree 4n - 6 and eps^2 ~ (|t|^2/L^2 - 1)^2 / 4
/// degree 4n - 4, their first corrections degree ~6n; n+1 Gauss points are exact to degree
/// 2n+1, so 3 (n+1) points integrate all of that exactly. Measured (minimum of this rule
/// against 8-point Gauss on 16 (n+1) spans, largest control-point move, over 80–200 admissible
/// equilibria per case up to the curvature limit; aluminium h = 0.3 and 0.1 mm, spring steel
/// 0.5 mm; 8–18 control points): at most 3e-8 L (24 points: 3e-6 L, the ill-conditioned
/// Bernstein basis' floor, also for 4 (n+1) points). The composite rule of 4 points on 2 (n+1)
/// spans used before (8 (n+1) nodes) moved it by up to 4.4e-3 L at 16 points and 0.1 L at 18
/// on tight bends: uniform spans under-resolve the ends, where a polynomial of degree n varies
/// on a scale ~1/n^2 in u (the error sat in the last span), and the soft near-null Bernstein
/// directions amplify the stretching integral's error (the midline itself moved ~1/100 of it).
int default_gauss_points(int control_points);

/// The energy quadrature `options` select for a plate of `control_points` control points, as
/// text: "gauss-legendre 48" (one rule of 48 points), "gauss-legendre 32x4" (32 spans of 4
/// points), "simpson 192" (intervals). Shapes solved under different rules differ (see
/// default_gauss_points), so a saved roadmap records it (io/roadmap_file.hpp).
std::string quadrature_description(const SolveOptions& options, int control_points);

/// One equilibrium.
struct Equilibrium {
  Grasp grasp;
  ControlPoints control_points;  ///< 2 x (n+1), the four grasped points exact
  EnergyParts energy;            ///< J
  bool converged = false;        ///< the stopping rule of SolveOptions was met
  int iterations = 0;            ///< Newton or CG iterations taken
  double gradient_norm = 0.0;    ///< max |dU/dq| at the result, N
  /// Smallest eigenvalue of d2U/dq2 at the result, N/m; NaN unless
  /// SolveOptions::compute_min_eigenvalue.
  double min_hessian_eigenvalue = 0.0;
  bool stable = false;  ///< Hessian positive definite (above roundoff; see SolveOptions)
};

/// Solves for equilibria of one plate. Immutable after construction; const methods are
/// thread-safe, so planner threads may share one solver.
class EquilibriumSolver {
 public:
  /// Throws InputError if the plate is not valid (see validate()); std::invalid_argument for an
  /// odd explicit simpson_intervals.
  explicit EquilibriumSolver(const Plate& plate, SolveOptions options = {});

  const Plate& plate() const { return plate_; }
  const SolveOptions& options() const { return options_; }
  const ElasticEnergy& energy() const { return energy_; }

  /// Deterministic default start: the default equilibrium of the exact elastica
  /// (ElasticaSolver::solve(grasp): stable, not self-crossing, with the grasp's tangent
  /// winding; a compressed plate buckled towards +x3), solved coarsely (tuning constants
  /// kStartElastica*) and fitted by least squares with u proportional to arc length, the four
  /// grasped points exact. For a grasp at or beyond full extension (chord >= L: the straight
  /// plate, or none), or if no elastica start converges, the cubic Hermite curve between the
  /// grasped ends with end tangents of length L, degree-elevated to n.
  ControlPoints default_start(const Grasp& grasp) const;

  /// Equilibrium from default_start(grasp). A start that is a saddle (e.g. a straight
  /// compressed Hermite fallback) is left deterministically so the midpoint moves to +x3.
  Equilibrium solve(const Grasp& grasp) const;
  /// Equilibrium from `warm_start` (2 x (n+1); its four grasped points are overwritten), for
  /// continuation along a path: the result stays on the branch of the start. Throws InputError
  /// if the column count is not n+1.
  Equilibrium solve(const Grasp& grasp, const ControlPoints& warm_start) const;

  /// Predictor–corrector continuation: the equilibrium for `grasp` continued from
  /// `warm_start`, an equilibrium (2 x (n+1)) of the nearby grasp `warm_grasp`. Newton starts
  /// from predicted_start() instead of warm_start, so a small grasp step converges in a few
  /// iterations (the plain warm start first has to undo the kink that moving the grasped points
  /// alone puts next to the moved edge). Same branch and same result, to the solver tolerance,
  /// as solve(grasp, warm_start). The conjugate-gradient method (the paper's) uses the plain warm
  /// start. Throws InputError if the column count is not n+1.
  Equilibrium solve(const Grasp& grasp, const ControlPoints& warm_start,
                    const Grasp& warm_grasp) const;
  /// The same continuation when the equilibrium before `warm_start` on the same straight grasp
  /// path is known too: Newton starts from predicted_start() with `earlier`, a second-order
  /// prediction. Same branch and same result, to the solver tolerance.
  Equilibrium solve(const Grasp& grasp, const ControlPoints& warm_start, const Grasp& warm_grasp,
                    const EarlierShape& earlier) const;

  /// solve(grasp, warm_start, warm_grasp) stopped as soon as a Newton step at a
  /// positive-definite Hessian moves no free coordinate by more than `accuracy` (m; then the
  /// distance to the minimum, to first order), or at the gradient tolerance: for a caller that
  /// only compares the result with a known shape to a tolerance well above `accuracy` (the
  /// planner's branch test). The conjugate-gradient method solves as usual.
  Equilibrium solve_to_accuracy(const Grasp& grasp, const ControlPoints& warm_start,
                                const Grasp& warm_grasp, double accuracy) const;

  /// The predictor of the continuation (first-order tangent): with q the free coordinates of
  /// `warm_start` (its grasped points set from `warm_grasp`), g and H the gradient and Hessian
  /// there (H^-1 by the Cholesky stability test's factor of H - 1e-14 trace(H) I) and dg the
  /// change of g when the grasped points move from warm_grasp to `grasp`
  /// (d2U/(dq dP) times that motion, linear in it), the start is q - H^-1 (g + dg): the
  /// equilibrium's sensitivity dq/dgrasp = -H^-1 d(dU/dq)/dgrasp applied to the grasp step, plus
  /// the Newton correction of any residual g. Its error is second order in the grasp step. Moves
  /// of the free points beyond tuning::kMaxPredictorStep L are scaled down to that (near a fold
  /// the sensitivity grows without bound). Returns warm_start itself, with the new grasp's
  /// points, when that factor does not exist (not a stable equilibrium: no tangent to follow).
  ///
  /// With `earlier`, the equilibrium q- of the grasp before warm_grasp on the same straight
  /// grasp path, the prediction is corrected by that step's own error: on the path, with the new
  /// grasp r times as far from warm_grasp as the earlier one on the other side, the predictor's
  /// error grows like r^2, so the start is the prediction plus r^2 (q- minus the prediction
  /// for the earlier grasp). Its error is third order. Since dg is linear in the motion, this
  /// is one pass too: (1 - r^2) q + r^2 q- - H^-1 ((1 - r^2) g + dg(M - r^2 M-)), M and M- the
  /// grasped points' motions to the new and the earlier grasp. If the three grasps are not on
  /// one line in that order, or the start would move further than the first-order one may, the
  /// first-order prediction is returned.
  ControlPoints predicted_start(const Grasp& grasp, const ControlPoints& warm_start,
                                const Grasp& warm_grasp,
                                const EarlierShape* earlier = nullptr) const;

  /// dU/d(x1, x3, theta) of the grasp at an equilibrium (N, N, N·m), by the envelope theorem:
  /// the gradient over P(n-1) and Pn (gradient_all) times their derivatives w.r.t. the grasp.
  /// The force the plate exerts on the second gripper along x1 is -dU/dx1.
  Eigen::Vector3d grasp_gradient(const Equilibrium& equilibrium) const;

 private:
  // Minimizes from `start` (its grasped points set from `grasp`), Newton stopping at steps of
  // at most `step_tolerance` m; from `fallback_start()` instead if set and the Hessian at
  // `start` is not positive definite.
  Equilibrium minimize_from(const Grasp& grasp, const ControlPoints& start, double step_tolerance,
                            const std::function<ControlPoints()>& fallback_start = {}) const;
  // predicted_start(), telling whether the second-order prediction was taken.
  ControlPoints predict(const Grasp& grasp, const ControlPoints& warm_start,
                        const Grasp& warm_grasp, const EarlierShape* earlier,
                        bool& second_order) const;
  // Throws InputError unless `points` has n+1 columns.
  void require_point_count(const ControlPoints& points) const;

  Plate plate_;
  SolveOptions options_;
  ElasticEnergy energy_;
  // The coarse exact elastica of the default start. Immutable, so copies of this solver may
  // share it.
  std::shared_ptr<const ElasticaSolver> start_model_;
  // For the derivatives remembered at this solver's recent results (predicted_start()).
  std::uint64_t identity_;
};

}  // namespace fprm
