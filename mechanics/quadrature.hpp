#pragma once
/// Quadrature rules on [0, 1] for the elastic energy integrals (paper eqs. 4–5).

#include <vector>

namespace fprm {

/// Nodes u_j in [0, 1], ascending, and weights w_j (summing to 1): ∫_0^1 f du ≈ sum_j w_j f(u_j).
struct QuadratureRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};

/// Composite Simpson with `intervals` equal intervals (even, >= 2, else throws
/// std::invalid_argument): intervals + 1 nodes, error O(intervals^-4).
QuadratureRule simpson_rule(int intervals);

/// Largest number of Gauss points per span gauss_legendre_rule accepts: the Newton iteration on
/// the three-term recurrence keeps nodes and weights to ~1e-15 far beyond it; 512 is 3x the
/// validator's rule at the paper's largest count (6 (n+1) = 300 at 50 control points).
inline constexpr int kMaxGaussPoints = 512;

/// Composite Gauss–Legendre: [0, 1] cut into `spans` equal spans (>= 1), `points`
/// (1 .. kMaxGaussPoints) Gauss points on each, spans * points nodes, none at the ends; exact for
/// polynomials of degree 2 points - 1 on each span. Throws std::invalid_argument outside those
/// ranges. One span (the solver's default) clusters the nodes towards the ends like Chebyshev
/// points, where a polynomial's features are finest.
QuadratureRule gauss_legendre_rule(int spans, int points);

}  // namespace fprm
