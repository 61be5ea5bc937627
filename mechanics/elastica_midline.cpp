#include "fprm/mechanics/elastica_midline.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_text.hpp"

namespace fprm {

namespace {

// The node indices 0, stride, 2 stride, ... and the last one.
std::vector<int> chord_nodes(int steps, int stride) {
  std::vector<int> nodes;
  for (int k = 0; k < steps; k += stride) nodes.push_back(k);
  nodes.push_back(steps);
  return nodes;
}

}  // namespace

double elastica_chord_error(const Plate& plate, const ElasticaSolution& solution, int stride) {
  const int steps = static_cast<int>(solution.nodes.cols()) - 1;
  const double spacing = plate.length / steps;
  const double curvature_rate = solution.force.norm() / plate.bending_stiffness();
  const std::vector<int> nodes = chord_nodes(steps, stride);
  double error = 0.0;
  for (std::size_t j = 0; j + 1 < nodes.size(); ++j) {
    const double arc = (nodes[j + 1] - nodes[j]) * spacing;
    const double curvature = std::max(std::abs(solution.curvature[nodes[j]]),
                                      std::abs(solution.curvature[nodes[j + 1]])) +
                             0.5 * curvature_rate * arc;
    error = std::max(error, curvature * arc * arc / 8.0);
  }
  return error + kElasticaNodeAccuracy * plate.length;
}

ElasticaMidline elastica_midline(const Plate& plate, const ElasticaSolution& solution,
                                 double tolerance, int max_steps) {
  const double floor = kElasticaNodeAccuracy * plate.length;
  if (!(tolerance > floor))
    throw InputError("", "chordal_tolerance", number_text(tolerance),
                     "must exceed the elastica's node accuracy " + number_text(floor) + " m");
  const int steps = static_cast<int>(solution.nodes.cols()) - 1;
  const double finest = elastica_chord_error(plate, solution, 1);
  if (finest > tolerance) {
    // The chord error falls as the square of the spacing.
    const double factor = std::ceil(std::sqrt((finest - floor) / (tolerance - floor)));
    if (!(factor * steps <= max_steps))
      throw InputError(
          "", "chordal_tolerance", number_text(tolerance),
          "needs more than " + std::to_string(max_steps) + " elastica steps along the plate");
    ElasticaOptions options;
    options.steps = static_cast<int>(factor) * steps;
    const ElasticaSolution finer =
        ElasticaSolver(plate, options).integrate(solution.curvature[0], solution.force);
    return elastica_midline(plate, finer, tolerance, max_steps);
  }
  int stride = steps;
  while (stride > 1 && elastica_chord_error(plate, solution, stride) > tolerance) --stride;
  const std::vector<int> nodes = chord_nodes(steps, stride);
  ElasticaMidline midline;
  midline.points.resize(2, static_cast<Eigen::Index>(nodes.size()));
  midline.normals.resize(2, midline.points.cols());
  for (std::size_t j = 0; j < nodes.size(); ++j) {
    const double angle = solution.angle[nodes[j]];
    midline.points.col(j) = solution.nodes.col(nodes[j]);
    midline.normals.col(j) << -std::sin(angle), std::cos(angle);
  }
  midline.error_bound = elastica_chord_error(plate, solution, stride);
  return midline;
}

}  // namespace fprm
