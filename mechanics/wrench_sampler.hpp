#pragma once
/// Equilibria without minimization: samples of the elastica's equilibrium manifold drawn in the
/// coordinates of the start wrench (docs/mechanics.md, "The wrench sampler"). Each sample is one
/// integration of the initial-value problem (ElasticaSolver::integrate), an equilibrium by
/// construction; it is kept if stable and admissible.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/grasp.hpp"

namespace fprm {

/// A start wrench: the curvature at the clamp, 1/m, and the constant internal force, N.
struct StartWrench {
  double curvature = 0.0;
  Eigen::Vector2d force = Eigen::Vector2d::Zero();
};

/// Why a drawn sample was not kept, the first reason that applies in this order: over the
/// plate's curvature limit somewhere; within it but unstable (a conjugate point in (0, L], or
/// at L); stable but the midline crosses itself; stable and admissible but the grasp is
/// outside the box.
enum class WrenchRejection { none, curvature, unstable, self_crossing, outside_box };

struct WrenchSamples {
  std::vector<ElasticaSolution> kept;  ///< in index order
  std::vector<std::uint64_t> indices;  ///< the sample index of each kept equilibrium
  std::size_t drawn = 0;
  /// Draws not kept, by reason (indexed by WrenchRejection; the entry of `none` stays 0).
  std::array<std::size_t, 5> rejected{};
  std::size_t rejected_by(WrenchRejection reason) const {
    return rejected[static_cast<std::size_t>(reason)];
  }
};

/// Draws start wrenches and keeps the stable, admissible equilibria they integrate to.
/// Immutable; const methods are thread-safe.
///
/// Sample `index` of `seed` comes from its own engine, std::mt19937_64 seeded from (seed, index),
/// so it does not depend on the samples drawn before it or on threads. Its start curvature is
/// uniform in [-kappa_max, kappa_max] (kappa_max = Plate::curvature_limit()); its force has a
/// uniform direction and a magnitude uniform in [0, force_bound()].
class WrenchSampler {
 public:
  /// The solver must outlive the sampler.
  explicit WrenchSampler(const ElasticaSolver& solver);

  /// kappa_max, 1/m: a larger start curvature is itself over the limit.
  double curvature_bound() const;
  /// N: 2 K^2 B / L^2 with K = kappa_max L >= pi/2 (2 K^2 / sin K below): the largest force whose
  /// line through the clamp can stand at a right angle to the clamp's tangent in an equilibrium
  /// within the curvature limit. A larger force admits only lines within 2 asin(K / sqrt(n L^2 /
  /// B)) of the tangent, and equilibria within 2 K B / (L |n|) < L / K of them: a nearly straight
  /// plate (docs/mechanics.md, "The wrench sampler", for the derivation).
  double force_bound() const;

  /// The start wrench of sample `index` of `seed`.
  StartWrench draw(std::uint64_t seed, std::uint64_t index) const;
  /// Why the equilibrium `e` would not be kept (none: it would), the box optional.
  WrenchRejection judge(const ElasticaSolution& e, const std::optional<GraspBounds>& box) const;
  /// Samples first .. first + count - 1 of `seed`, integrated and judged; with `box`, only
  /// grasps inside it are kept. Stops once `max_kept` are kept.
  WrenchSamples sample(std::uint64_t seed, std::uint64_t first, std::size_t count,
                       const std::optional<GraspBounds>& box = std::nullopt,
                       std::size_t max_kept = std::numeric_limits<std::size_t>::max()) const;

 private:
  const ElasticaSolver& solver_;
};

/// The Bézier model's start from the elastica's equilibrium `e` for `plate`: the least-squares
/// Bézier curve of plate.control_points points through e's nodes at parameters proportional to
/// arc length, its four grasped points held (EquilibriumSolver fits its default start so).
ControlPoints bezier_start(const Plate& plate, const ElasticaSolution& e);

}  // namespace fprm
