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

/// Largest number of Gauss points per span gauss_legendre_rule accepts. Measured: nodes and
/// weights stay exact to ~4e-16 (monomials up to degree 2 points - 1) up to it, and building the
/// rule costs O(points^2): ~2 ms for 300 points, 0.25 s for 4096. The validator's rule,
/// 6 (n+1) points, stays below it up to 682 control points (the paper goes up to 50).
inline constexpr int kMaxGaussPoints = 4096;

/// Composite Gauss–Legendre: [0, 1] cut into `spans` equal spans (>= 1), `points`
/// (1 .. kMaxGaussPoints) Gauss points on each, spans * points nodes, none at the ends; exact for
/// polynomials of degree 2 points - 1 on each span. Throws std::invalid_argument outside those
/// ranges. One span (the solver's default) clusters the nodes towards the ends like Chebyshev
/// points, where a polynomial's features are finest.
QuadratureRule gauss_legendre_rule(int spans, int points);

}  // namespace fprm
