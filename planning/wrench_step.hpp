#pragma once
/// Steps that change the plate's end wrench rather than its grasp coordinates (docs/planner.md,
/// "Wrench steps"). Near a straight or gently bent plate most straight lines in grasp
/// coordinates stretch the plate or bend it into an S, and only a thin cone of them bends it the
/// way a fitter does, by a moment at the edges; equal changes of the bending moment and force at
/// the clamped edge change the shape by comparable amounts in every direction, the pure bend
/// among them. The grasp a changed wrench leads to is found by integrating the exact elastica.

#include <Eigen/Core>
#include <optional>

#include "fprm/geometry/bezier_curve.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/grasp.hpp"
#include "fprm/mechanics/plate.hpp"
#include "fprm/mechanics/wrench_sampler.hpp"

namespace fprm {

/// Immutable; const methods are thread-safe.
class WrenchStep {
 public:
  /// `length` (m) sizes the wrench changes: a start curvature change of length / L^2 turns the
  /// free end's tangent by about length / L, so the plate near it moves by about `length`; a
  /// force change of 3 B length / L^3 deflects the end of a cantilever by `length` (F L^3 / 3B).
  /// Each is the standard deviation of its uniform draw (the half-width over sqrt 3).
  WrenchStep(const Plate& plate, double length);

  /// The start wrench of the elastica fitted to the equilibrium `shape` (2 x (n+1), plate frame)
  /// of `grasp`; nullopt when the fit does not converge.
  std::optional<StartWrench> fit(const Grasp& grasp, const ControlPoints& shape) const;

  /// The grasp reached when the start curvature of `start` changes by draw[0] and its force by
  /// (draw[1], draw[2]) times sqrt 3 times their scales, `draw` in [-1, 1]^3: the end of the
  /// elastica integrated from the changed wrench. An aim for the local planner, which solves the
  /// plate's own model along the step: the elastica is integrated coarsely (64 RK4 steps).
  Grasp aim(const StartWrench& start, const Eigen::Vector3d& draw) const;

  double curvature_scale() const { return curvature_scale_; }  ///< 1/m
  double force_scale() const { return force_scale_; }          ///< N

 private:
  ElasticaSolver elastica_;
  double curvature_scale_;
  double force_scale_;
};

}  // namespace fprm
