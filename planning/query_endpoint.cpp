#include "fprm/planning/query_endpoint.hpp"

#include <algorithm>
#include <sstream>

#include "fprm/geometry/input_error.hpp"

namespace fprm {

namespace {

std::string grasp_text(const Grasp& g) {
  std::ostringstream out;
  out << "[" << g.x1 << ", " << g.x3 << ", " << g.theta << "]";
  return out.str();
}

}  // namespace

Configuration checked_query_endpoint(const ShapeSolver& solver,
                                     const ConfigurationValidator& validator,
                                     const Configuration& given, const char* field) {
  const ShapeResult solved =
      given.shape.cols() > 0 ? solver.solve(given.grasp, given.shape) : solver.solve(given.grasp);
  if (!solved.admissible)
    throw InputError("", field, grasp_text(given.grasp),
                     "the equilibrium for this grasp is unstable, did not converge, or exceeds the "
                     "elastic limits");
  Configuration out = given;
  out.shape = solved.shape;
  if (!validator.is_valid(out))
    throw InputError("", field, grasp_text(given.grasp), validator.explain(out));
  return out;
}

void include_grasp(GraspBounds& b, const Grasp& q) {
  b.min = Grasp{std::min(b.min.x1, q.x1), std::min(b.min.x3, q.x3), std::min(b.min.theta, q.theta)};
  b.max = Grasp{std::max(b.max.x1, q.x1), std::max(b.max.x3, q.x3), std::max(b.max.theta, q.theta)};
}

}  // namespace fprm
