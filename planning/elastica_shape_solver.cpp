#include "fprm/planning/elastica_shape_solver.hpp"

#include <functional>
#include <limits>
#include <string_view>

#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/elastic_limits_along_blend.hpp"
#include "fprm/mechanics/elastica_shape.hpp"
#include "fprm/mechanics/plate_shape.hpp"

namespace fprm {

namespace {

const Plate& validated(const Plate& plate) {
  validate(plate);
  return plate;
}

std::uint64_t shape_key(const ControlPoints& shape) {
  const std::string_view bytes(reinterpret_cast<const char*>(shape.data()),
                               sizeof(double) * static_cast<std::size_t>(shape.size()));
  return std::hash<std::string_view>{}(bytes);
}

}  // namespace

ElasticaShapeSolver::ElasticaShapeSolver(const Plate& plate, double chordal_tolerance)
    : segments_(elastica_shape_segments(validated(plate), chordal_tolerance)),
      solver_(plate, elastica_shape_options(plate, segments_)) {}

ShapeResult ElasticaShapeSolver::compute(const Grasp& grasp,
                                         const ControlPoints* warm_start) const {
  return judged(warm_start ? continued_elastica(solver_, grasp, *warm_start)
                           : solver_.solve(grasp));
}

ShapeResult ElasticaShapeSolver::judged(const ElasticaSolution& solution) const {
  ShapeResult result;
  result.shape = elastica_shape(solution, segments_);
  const Plate& plate = solver_.plate();
  const ElasticCheck limits = check_elastica_limits(plate, solution);
  result.self_distance = shape_self_distance(plate, result.shape);
  result.admissible = solution.converged && solution.stable && !solution.self_crossing &&
                      limits.admissible && result.self_distance >= plate.thickness;
  if (result.admissible) remember(result.shape, {solution.curvature[0], solution.force});
  return result;
}

bool ElasticaShapeSolver::blend_admissible(const ControlPoints& a, const ControlPoints& b) const {
  return elastica_limits_along_blend(solver_.plate(), a, b).within;
}

std::optional<StartWrench> ElasticaShapeSolver::start_of(const ControlPoints& shape) const {
  const std::lock_guard<std::mutex> lock(starts_mutex_);
  const auto found = starts_.find(shape_key(shape));
  if (found == starts_.end()) return std::nullopt;
  return found->second;
}

void ElasticaShapeSolver::remember(const ControlPoints& shape, const StartWrench& start) const {
  const std::lock_guard<std::mutex> lock(starts_mutex_);
  starts_[shape_key(shape)] = start;
}

double ElasticaShapeSolver::shape_energy(const ControlPoints& shape) const {
  return polyline_bending_energy(solver_.plate(), shape);
}

std::vector<StartWrench> planned_starts(const ElasticaShapeSolver& solver,
                                        const std::vector<Configuration>& path) {
  std::vector<StartWrench> starts;
  starts.reserve(path.size());
  for (const Configuration& waypoint : path)
    starts.push_back(solver.start_of(waypoint.shape)
                         .value_or(StartWrench{std::numeric_limits<double>::quiet_NaN(),
                                               Eigen::Vector2d::Zero()}));
  return starts;
}

}  // namespace fprm
