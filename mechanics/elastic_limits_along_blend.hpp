#pragma once
/// The elastic limits over the whole motion of one path step, not only at its ends.

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/plate.hpp"

namespace fprm {

/// Upper bounds of strain and curvature over every shape (1 - s) a + s b, s in [0, 1], at the
/// same parameters u as check_elastic_limits (docs/path-format.md, "What a valid path
/// guarantees"). Strains are dimensionless, curvatures in 1/m.
struct BlendElasticBound {
  double max_strain = 0.0;       ///< bound of max over s and u of |eps(u)|
  double max_curvature = 0.0;    ///< bound of max over s and u of chi(u)
  double strain_limit = 0.0;     ///< epsilon_max of the material
  double curvature_limit = 0.0;  ///< 2 epsilon_max / h
  bool within = false;           ///< both bounds within their limits
};

/// At a fixed u the blend's tangent T(s) and second derivative D(s) are affine in s (the
/// hodographs are linear in the control points), so:
/// - |T(s)| is convex: it lies between its least value on the segment (the distance from the
///   origin to the segment T(0)T(1)) and max(|T(0)|, |T(1)|), which bounds |eps| exactly;
/// - T(s) x D(s) is a quadratic in s, whose largest magnitude on [0, 1] is exact; divided by
///   the least |T|^3 it bounds chi = |T x D| / |T|^3 from above.
/// The bound is attained when a = b and tightens as the step shrinks. Thread-safe.
BlendElasticBound elastic_limits_along_blend(const Plate& plate, const ControlPoints& a,
                                             const ControlPoints& b,
                                             int samples = kElasticLimitSamples);

/// The same bounds over every blend (1 - s) a + s b of two elastica shapes (elastica_shape.hpp:
/// polylines of K >= 3 vertices at equal arc length l = L / (K - 1)), whose curvature is the
/// turning angle phi at an inner vertex per length l (exact on an arc: its chords turn by
/// kappa l). The two segments at a vertex are affine in s, so their cross and dot products are
/// quadratics and tan phi their ratio, whose largest magnitude over s is found exactly (at an end
/// or a root of a quadratic) while the dot product stays positive (else |phi| is bounded by pi).
/// The elastica is inextensible: max_strain is 0. Thread-safe.
BlendElasticBound elastica_limits_along_blend(const Plate& plate, const Eigen::Matrix2Xd& a,
                                              const Eigen::Matrix2Xd& b);

}  // namespace fprm
