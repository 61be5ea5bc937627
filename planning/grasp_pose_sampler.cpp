#include "fprm/planning/grasp_pose_sampler.hpp"

#include <tbb/parallel_for.h>

#include "fprm/mechanics/plate_shape.hpp"
#include "fprm/planning/random_streams.hpp"

namespace fprm {

GraspPoseSampler::GraspPoseSampler(const Plate& plate, const ShapeSolver& solver,
                                   const ConfigurationValidator& validator,
                                   const PlannerOptions& options)
    : solver_(solver), validator_(validator), options_(options) {
  if (options.sampler != GraspSampling::wrench) return;
  elastica_ = std::make_unique<const ElasticaSolver>(plate);
  wrench_ = std::make_unique<const WrenchSampler>(*elastica_);
}

GraspPoseSampler::~GraspPoseSampler() = default;

ShapeResult GraspPoseSampler::solve_sample(std::uint64_t index, std::mt19937_64& engine,
                                           Grasp& grasp) const {
  if (!wrench_) {
    grasp = uniform_grasp(engine, options_.grasp_bounds);
    return solver_.solve(grasp);
  }
  const std::uint64_t draws = planner_tuning::kWrenchDrawsPerGrasp;
  const WrenchSamples drawn =
      wrench_->sample(options_.seed, index * draws, draws, options_.grasp_bounds, 1);
  if (drawn.kept.empty()) return {};
  const ElasticaSolution& e = drawn.kept.front();
  grasp = e.grasp;
  // The sampled elastica is the warm start: its trace for an elastica solver, its Bezier fit
  // for a Bezier one.
  if (shapes_are_polylines(elastica_->plate())) return solver_.solve(grasp, e.nodes);
  return solver_.solve(grasp, bezier_start(elastica_->plate(), e));
}

GraspPoseSampler::Samples GraspPoseSampler::sample(std::uint64_t first, std::size_t count,
                                                   const Configuration& start) const {
  std::vector<std::vector<Configuration>> found(count);
  std::vector<char> admissible(count, 0);
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
    std::mt19937_64 engine = random_stream(options_.seed, kGraspSampleStream, first + i);
    Configuration sample;
    if (options_.rigid) {
      sample.grasp = start.grasp;
      sample.shape = start.shape;
    } else {
      ShapeResult solved = solve_sample(first + i, engine, sample.grasp);
      if (!solved.admissible) return;
      sample.shape = std::move(solved.shape);
    }
    admissible[i] = 1;
    std::vector<Pose> poses(options_.poses_per_grasp);
    for (Pose& pose : poses) {
      const Eigen::AlignedBox3d& w = options_.workspace;
      for (int d = 0; d < 3; ++d) pose.translation[d] = uniform(engine, w.min()[d], w.max()[d]);
      pose.rotation = uniform_rotation_vector(engine);
    }
    const std::vector<bool> valid = validator_.valid_poses(sample.shape, poses);
    for (std::size_t k = 0; k < poses.size(); ++k) {
      if (!valid[k]) continue;
      found[i].push_back(sample);
      found[i].back().pose = poses[k];
    }
  });
  Samples samples;
  for (std::size_t i = 0; i < count; ++i) {
    samples.admissible += admissible[i];
    for (Configuration& c : found[i]) samples.configurations.push_back(std::move(c));
  }
  return samples;
}

}  // namespace fprm
