#include "fprm/planning/grasp_pose_sampler.hpp"

#include <gtest/gtest.h>

#include "tests/planning/planner_parts.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

using GraspPoseSamplerTest = test::PlannerPartsTest;

bool same(const Configuration& a, const Configuration& b) {
  return a.grasp.x1 == b.grasp.x1 && a.grasp.x3 == b.grasp.x3 && a.grasp.theta == b.grasp.theta &&
         a.pose.translation == b.pose.translation && a.pose.rotation == b.pose.rotation &&
         a.shape == b.shape;
}

TEST_F(GraspPoseSamplerTest, SampleIDependsOnItsStreamIndexOnly) {
  // A roadmap restored from a file continues at a stream position: sampling 0..5 at once must
  // give exactly what 0..2 and then 3..5 give.
  const GraspPoseSampler sampler(solver, validator, options);
  const GraspPoseSampler::Samples whole = sampler.sample(0, 6, start());
  GraspPoseSampler::Samples first = sampler.sample(0, 3, start());
  const GraspPoseSampler::Samples second = sampler.sample(3, 3, start());
  first.configurations.insert(first.configurations.end(), second.configurations.begin(),
                              second.configurations.end());
  ASSERT_FALSE(whole.configurations.empty());
  ASSERT_EQ(whole.configurations.size(), first.configurations.size());
  for (std::size_t i = 0; i < whole.configurations.size(); ++i)
    EXPECT_TRUE(same(whole.configurations[i], first.configurations[i])) << "sample " << i;
  EXPECT_EQ(whole.admissible, first.admissible + second.admissible);
}

TEST_F(GraspPoseSamplerTest, ReturnsValidEquilibriaInTheWorkspace) {
  const GraspPoseSampler sampler(solver, validator, options);
  const GraspPoseSampler::Samples samples = sampler.sample(0, 8, start());
  ASSERT_FALSE(samples.configurations.empty());
  EXPECT_LE(samples.admissible, 8u);
  EXPECT_LE(samples.configurations.size(), samples.admissible * options.poses_per_grasp);
  for (const Configuration& c : samples.configurations) {
    EXPECT_TRUE(validator.is_valid(c));
    const ShapeResult cold = solver.solve(c.grasp);
    EXPECT_TRUE(cold.admissible);
    EXPECT_TRUE(test::near(cold.shape, c.shape, 0.0));
    EXPECT_TRUE(options.workspace.contains(c.pose.translation));
  }
}

TEST_F(GraspPoseSamplerTest, RigidBaselineKeepsTheStartsGraspAndShape) {
  options.rigid = true;
  const GraspPoseSampler sampler(solver, validator, options);
  const Configuration s = start();
  const GraspPoseSampler::Samples samples = sampler.sample(0, 4, s);
  EXPECT_EQ(samples.admissible, 4u);
  ASSERT_FALSE(samples.configurations.empty());
  for (const Configuration& c : samples.configurations) {
    EXPECT_EQ(c.grasp.x1, s.grasp.x1);
    EXPECT_EQ(c.grasp.theta, s.grasp.theta);
    EXPECT_TRUE(test::near(c.shape, s.shape, 0.0));
  }
}

}  // namespace
}  // namespace fprm
