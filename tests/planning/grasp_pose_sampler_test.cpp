#include "fprm/planning/grasp_pose_sampler.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "fprm/mechanics/arc_length_resampling.hpp"
#include "fprm/mechanics/wrench_sampler.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"
#include "tests/planning/planner_parts.hpp"
#include "tests/support/eigen_compare.hpp"
#include "tests/support/test_plates.hpp"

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
  for (const GraspSampling sampling : {GraspSampling::grasp, GraspSampling::wrench}) {
    options.sampler = sampling;
    const GraspPoseSampler sampler(plate, solver, validator, options);
    const GraspPoseSampler::Samples whole = sampler.sample(0, 6, start());
    GraspPoseSampler::Samples first = sampler.sample(0, 3, start());
    const GraspPoseSampler::Samples second = sampler.sample(3, 3, start());
    first.configurations.insert(first.configurations.end(), second.configurations.begin(),
                                second.configurations.end());
    ASSERT_FALSE(whole.configurations.empty()) << to_string(sampling);
    ASSERT_EQ(whole.configurations.size(), first.configurations.size()) << to_string(sampling);
    for (std::size_t i = 0; i < whole.configurations.size(); ++i)
      EXPECT_TRUE(same(whole.configurations[i], first.configurations[i]))
          << to_string(sampling) << " sample " << i;
    EXPECT_EQ(whole.admissible, first.admissible + second.admissible) << to_string(sampling);
  }
}

TEST_F(GraspPoseSamplerTest, WrenchSamplingTakesTheFirstKeptWrenchOfEachBlock) {
  options.sampler = GraspSampling::wrench;
  const GraspPoseSampler sampler(plate, solver, validator, options);
  const GraspPoseSampler::Samples samples = sampler.sample(0, 8, start());
  ASSERT_FALSE(samples.configurations.empty());
  const ElasticaSolver elastica(plate);
  const WrenchSampler wrench(elastica);
  const GraspBounds& box = options.grasp_bounds;
  std::vector<Grasp> expected;
  for (std::uint64_t i = 0; i < 8; ++i) {
    const std::uint64_t k = planner_tuning::kWrenchDrawsPerGrasp;
    const WrenchSamples block = wrench.sample(options.seed, i * k, k, box);
    if (!block.kept.empty()) expected.push_back(block.kept.front().grasp);
  }
  for (const Configuration& c : samples.configurations) {
    EXPECT_TRUE(box.contains(c.grasp));
    EXPECT_TRUE(std::any_of(expected.begin(), expected.end(),
                            [&](const Grasp& g) {
                              return g.x1 == c.grasp.x1 && g.x3 == c.grasp.x3 &&
                                     g.theta == c.grasp.theta;
                            }))
        << c.grasp.x1 << " " << c.grasp.x3 << " " << c.grasp.theta;
    EXPECT_TRUE(validator.is_valid(c));
  }
}

TEST(GraspPoseSamplerWrench, BezierEquilibriaFollowTheElasticaSamples) {
  // The planner's solver on the belt: each wrench-sampled grasp's Bézier equilibrium, solved
  // warm from the elastica's shape, is admissible and on the elastica's branch.
  const Plate belt = test::spring_steel_belt();
  const EquilibriumShapeSolver solver(belt);
  BoxWorld world;
  world.workspace = Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  const BoxWorldValidator validator(belt, world);
  PlannerOptions options = resolved(test::test_options(3, world), belt);
  options.poses_per_grasp = 1;
  options.sampler = GraspSampling::wrench;
  const GraspPoseSampler sampler(belt, solver, validator, options);
  const std::size_t count = 16;
  const GraspPoseSampler::Samples samples = sampler.sample(0, count, Configuration{});
  // Uniform grasps in these bounds give an admissible equilibrium half of the time (docs/
  // mechanics.md, "The wrench sampler"); wrench samples are admissible elastica equilibria.
  EXPECT_GE(samples.admissible, count * 3 / 4);
  const ElasticaSolver elastica(belt);
  const WrenchSampler wrench(elastica);
  const GraspBounds& box = options.grasp_bounds;
  std::size_t compared = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const std::uint64_t k = planner_tuning::kWrenchDrawsPerGrasp;
    const WrenchSamples block = wrench.sample(options.seed, i * k, k, box, 1);
    if (block.kept.empty()) continue;
    const ElasticaSolution& e = block.kept.front();
    for (const Configuration& c : samples.configurations) {
      if (c.grasp.x1 != e.grasp.x1 || c.grasp.x3 != e.grasp.x3) continue;
      const Eigen::Matrix2Xd midline = resample_by_arc_length(sample_bezier(c.shape, 400), 64);
      EXPECT_LT((midline - resample_by_arc_length(e.nodes, 64)).colwise().norm().maxCoeff(),
                0.02 * belt.length)
          << "sample " << i;
      ++compared;
    }
  }
  EXPECT_EQ(compared, samples.configurations.size());
}

TEST_F(GraspPoseSamplerTest, ReturnsValidEquilibriaInTheWorkspace) {
  const GraspPoseSampler sampler(plate, solver, validator, options);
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
  const GraspPoseSampler sampler(plate, solver, validator, options);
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
