#pragma once
/// OMPL state sampler of PlateStateSpace: states whose shape is an admissible equilibrium.

#include <ompl/base/StateSampler.h>

namespace fprm::ompl_bridge {

class PlateStateSpace;

/// sampleUniform: a grasp uniform in the space's grasp box (drawn again until its cold-solved
/// equilibrium is admissible, as f-PRM's basic step samples grasps), a translation uniform in
/// the workspace and a rotation uniform over SO(3); the pose is not checked (that is the
/// validity checker's job). sampleUniformNear / sampleGaussian: grasp, translation and rotation
/// perturbed around `near` (the distance in ConfigurationMetric units, so angles by distance /
/// L), the shape solved warm-started from `near`'s, so that the sample lies on its branch. A
/// state whose shape is not admissible is marked so (the validity checker rejects it).
class EquilibriumStateSampler : public ompl::base::StateSampler {
 public:
  explicit EquilibriumStateSampler(const PlateStateSpace* space);

  void sampleUniform(ompl::base::State* state) override;
  void sampleUniformNear(ompl::base::State* state, const ompl::base::State* near,
                         double distance) override;
  void sampleGaussian(ompl::base::State* state, const ompl::base::State* mean,
                      double std_dev) override;

 private:
  /// Draws a perturbation of `near` of scale `spread`: uniform in [-spread, spread] per
  /// coordinate or, if `gaussian`, normal with that standard deviation.
  void sample_around(ompl::base::State* state, const ompl::base::State* near, double spread,
                     bool gaussian);

  const PlateStateSpace& plate_space_;
};

}  // namespace fprm::ompl_bridge
