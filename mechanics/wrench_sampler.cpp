#include "fprm/mechanics/wrench_sampler.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "fprm/mechanics/default_start.hpp"

namespace fprm {

namespace {

std::mt19937_64 sample_engine(std::uint64_t seed, std::uint64_t index) {
  // std::seed_seq spreads the four 32-bit halves over the whole engine state (its algorithm is
  // fixed by the standard, so the stream is the same on every platform).
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(index),
                         static_cast<std::uint32_t>(index >> 32)};
  return std::mt19937_64(sequence);
}

}  // namespace

WrenchSampler::WrenchSampler(const ElasticaSolver& solver) : solver_(solver) {}

double WrenchSampler::curvature_bound() const { return solver_.plate().curvature_limit(); }

double WrenchSampler::force_bound() const {
  // With |kappa| <= K (in units of 1/L) the moment balance kappa(s) - kappa(0) = n1 x3(s) -
  // n3 x1(s) keeps every point within 2 K / |n| of the force's line through the clamp. A plate
  // leaving the clamp at the angle beta <= pi/2 to that line cannot turn parallel to it before
  // an arc beta / K, by which it is at least (1 - cos beta) / K away (sin K / K at beta = pi/2
  // when the plate is shorter than that arc): |n| <= 2 K^2 / (1 - cos beta), 2 K^2 at a right
  // angle.
  const Plate& plate = solver_.plate();
  const double k = plate.curvature_limit() * plate.length;
  const double at_right_angle =
      k >= std::numbers::pi / 2.0 ? 2.0 * k * k : 2.0 * k * k / std::sin(k);
  return at_right_angle * plate.bending_stiffness() / (plate.length * plate.length);
}

StartWrench WrenchSampler::draw(std::uint64_t seed, std::uint64_t index) const {
  std::mt19937_64 engine = sample_engine(seed, index);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  StartWrench w;
  w.curvature = curvature_bound() * (2.0 * unit(engine) - 1.0);
  const double direction = 2.0 * std::numbers::pi * unit(engine);
  const double magnitude = force_bound() * unit(engine);
  w.force = magnitude * Eigen::Vector2d(std::cos(direction), std::sin(direction));
  return w;
}

WrenchRejection WrenchSampler::judge(const ElasticaSolution& e,
                                     const std::optional<GraspBounds>& box) const {
  // The elastica is inextensible: its only strain is the bending strain kappa h / 2, within
  // epsilon_max exactly when the curvature is within the limit 2 epsilon_max / h.
  if (e.max_curvature > curvature_bound()) return WrenchRejection::curvature;
  if (!e.stable) return WrenchRejection::unstable;
  if (e.self_crossing) return WrenchRejection::self_crossing;
  if (box && !box->contains(e.grasp)) return WrenchRejection::outside_box;
  return WrenchRejection::none;
}

WrenchSamples WrenchSampler::sample(std::uint64_t seed, std::uint64_t first, std::size_t count,
                                    const std::optional<GraspBounds>& box,
                                    std::size_t max_kept) const {
  WrenchSamples out;
  for (std::uint64_t index = first; index < first + count && out.kept.size() < max_kept; ++index) {
    const StartWrench w = draw(seed, index);
    ElasticaSolution e = solver_.integrate(w.curvature, w.force);
    ++out.drawn;
    const WrenchRejection reason = judge(e, box);
    if (reason != WrenchRejection::none) {
      ++out.rejected[static_cast<std::size_t>(reason)];
      continue;
    }
    out.kept.push_back(std::move(e));
    out.indices.push_back(index);
  }
  return out;
}

ControlPoints bezier_start(const Plate& plate, const ElasticaSolution& e) {
  return fit_arc_length_samples(plate, e.grasp, e.nodes);
}

}  // namespace fprm
