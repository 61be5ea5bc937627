#pragma once
/// Deterministic random streams: one independent engine per (seed, purpose, index), so that the
/// planner's results do not depend on how work is spread over threads. No global engine.

#include <Eigen/Core>
#include <cstdint>
#include <random>

#include "fprm/mechanics/grasp.hpp"

namespace fprm {

/// SplitMix64 finalizer (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
std::uint64_t splitmix64(std::uint64_t x);

/// Purposes of the planner's streams (random_stream's second key), one per kind of random
/// choice, so that no two parts of the planner draw from the same stream.
enum PlannerStream : std::uint64_t {
  kGraspSampleStream = 1,
  kWalkSelectionStream = 2,
  kWalkStream = 3,
  kSlideSelectionStream = 4,
  kTreeTargetStream = 5
};

/// The engine of stream `index` for `purpose` under `seed`.
std::mt19937_64 random_stream(std::uint64_t seed, std::uint64_t purpose, std::uint64_t index);

/// Uniform real in [lo, hi].
double uniform(std::mt19937_64& engine, double lo, double hi);

/// A grasp uniform in `bounds`, drawn x1, x3, theta in that order.
Grasp uniform_grasp(std::mt19937_64& engine, const GraspBounds& bounds);

/// A rotation vector uniformly distributed over SO(3) (Shoemake's uniform unit quaternion).
Eigen::Vector3d uniform_rotation_vector(std::mt19937_64& engine);

/// A unit vector uniformly distributed on the sphere S^(d-1).
Eigen::VectorXd uniform_direction(std::mt19937_64& engine, int dimension);

}  // namespace fprm
