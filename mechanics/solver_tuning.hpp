#pragma once
// Tuning constants of the equilibrium solvers, in one place (internal header, not installed).

namespace fprm::tuning {

// Armijo sufficient-decrease constant and backtracking factor: the textbook values of Nocedal &
// Wright, "Numerical Optimization", 2nd ed., section 3.1 (c1 = 1e-4, halving).
inline constexpr double kArmijo = 1e-4;
inline constexpr double kBacktrackFactor = 0.5;
// 2^-50 ~ 1e-15: beyond this the step is below the roundoff of the coordinates.
inline constexpr int kMaxBacktracks = 50;

// Wolfe curvature constant for the conjugate-gradient line search: 0.1, the value Nocedal & Wright
// (section 5.2) recommend for nonlinear CG; the bracketing/zoom gets at most this many trials.
inline constexpr double kWolfeCurvature = 0.1;
inline constexpr int kMaxWolfeTrials = 40;
// Relative roundoff of an energy evaluation (a sum of ~100 node terms of similar size, each to
// ~1e-15): energy differences below this times |U| are noise.
inline constexpr double kEnergyNoise = 1e-13;

// Trust region of the Newton minimizer at an indefinite Hessian (Nocedal & Wright algorithm
// 4.1: shrink by 4 below a ratio of 1/4, double above 3/4 at the boundary, accept above
// kAcceptRatio), in units of L; kMaxTrustRadius also caps the Newton step at a positive-definite
// Hessian before its backtracking line search:
// start at 0.1 L (a typical shape change between the default start and the minimum), never
// beyond L (a larger change of a control point is no longer a shape of this plate).
inline constexpr double kInitialTrustRadius = 0.1;
inline constexpr double kMaxTrustRadius = 1.0;
inline constexpr double kAcceptRatio = 1e-4;
// Newton steps shorter than this fraction of L (at a positive-definite Hessian) are taken whole,
// without the trust-region ratio test, and the Hessian is then kept for the next steps (chord
// steps, gradient only) while they stay this short and the gradient keeps falling. There the
// iteration is in its quadratic regime (measured on the belt: the step after a 1e-3 L step is
// ~1e-6 L) and the energy change a step predicts falls below the roundoff of U, so the ratio
// test would be noise.
inline constexpr double kFullStepLength = 1e-3;
// A chord step must shrink max |dU/dq| at least this much, else the Hessian is refreshed. A
// chord step costs a gradient, ~1/4 of a gradient + Hessian evaluation at 16 points (measured);
// a fresh Newton step converges quadratically, so a chord contraction weaker than ~1/4 per
// gradient evaluation is slower than refreshing (measured on the 16-point belt: warm steps whose
// chord phase contracted by ~0.27 per step took 9 chord steps, 3 after the refresh).
inline constexpr double kChordContraction = 0.25;

// Longest move of a free control point (fraction of L) that the continuation predictor takes:
// the tangent dq/dgrasp grows without bound at a fold, where a first-order prediction means
// nothing; 0.1 L is the initial trust radius (a typical shape change between a start and its
// minimum). A local-planner step moves no point by more than its resolution (L/100 by default),
// so ordinary predictions stay far below this.
inline constexpr double kMaxPredictorStep = 0.1;

// How far (relative to the new step) the new grasp may lie off the line through the earlier
// grasp and the warm start's for the second-order predictor: well above the roundoff of
// grasps interpolated on one line (~1e-16), well below any turn of a grasp path.
inline constexpr double kCollinearGrasps = 1e-9;

// Hessian eigenvalues within this fraction of the largest |eigenvalue| count as zero. Assembly
// roundoff is ~1e-16 of the largest entry times a few node sums; genuine small eigenvalues go
// far lower than one might expect: thin-plate bending modes sit ~1e-9 below the stretching
// modes (h/L = 1e-3), and high-degree Bernstein bases add near-null directions (24 control
// points: 1.4e-13 measured). 1e-14 keeps a 10x margin above roundoff.
inline constexpr double kEigenvalueFloor = 1e-14;

// Length (fraction of L, largest control-point move) of the first trial step along a direction
// of negative curvature: the clamped–clamped buckle amplitude is (2/pi) sqrt(delta) L, 0.02 L at
// 0.1 % end-shortening and 0.2 L at 10 %, so 0.05 L is of the right size and the line search
// shortens it when needed.
inline constexpr double kEscapeStepLength = 0.05;

// Gauss–Legendre points of the default rule (one span) per control point: 3, i.e. exact for the
// integrands' polynomial part of degree ~6n (reasoning and measurements at
// default_gauss_points). Measured worst minimum moves on tight admissible bends against a
// converged rule, 16 control points (box aluminium / belt steel / 0.1 mm foil): 2 (n+1) points
// 1.1e-5 / 3.4e-5 / 1.2e-4 L, 2.5 (n+1) 4e-7 / 9e-8 / 1.1e-5 L, 3 (n+1) < 3e-8 L on all three.
inline constexpr int kGaussPointsPerControlPoint = 3;

// The default start's elastica (docs/mechanics.md, "The default start"): RK4 steps (at least
// twice the control points, so the least-squares fit is overdetermined) and the end-point
// tolerance (fraction of L). A start only has to lie in the basin of the Bézier minimum, which
// is itself ~1e-4 L from the exact shape at 16 points; 32 steps put the end within ~1e-5 L of
// the exact elastica's at curvatures up to 16/L (clamped buckle at x1 = 0.2 L).
inline constexpr int kStartElasticaSteps = 32;
inline constexpr double kStartElasticaTolerance = 1e-6;

// Default iteration caps: Newton converges in 5-30 iterations from the default start on every
// grasp of the tests; CG needs up to ~1e5 on a locked thin plate (condition number ~1e8).
inline constexpr int kNewtonMaxIterations = 200;
inline constexpr int kConjugateGradientMaxIterations = 200000;

}  // namespace fprm::tuning
