#include "fprm/planning/path_validator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/elastic_limits_along_blend.hpp"
#include "fprm/mechanics/elastica_shape.hpp"
#include "fprm/mechanics/plate_shape.hpp"
#include "fprm/planning/configuration_motion.hpp"
#include "fprm/planning/motion_certificate.hpp"
#include "fprm/planning/planner_options.hpp"

namespace fprm {

namespace {

std::string metres(double value) {
  std::ostringstream out;
  out.precision(4);
  out << value << " m";
  return out.str();
}

std::string fraction(double value) {
  std::ostringstream out;
  out.precision(3);
  out << value;
  return out.str();
}

// The bound that a step's blend exceeds, e.g. "curvature up to 31.2 1/m, the limit 24 1/m".
std::string blend_excess(const BlendElasticBound& along) {
  std::ostringstream out;
  out.precision(3);
  if (!(along.max_curvature <= along.curvature_limit))
    out << "curvature up to " << along.max_curvature << " 1/m, the limit " << along.curvature_limit
        << " 1/m";
  if (!(along.max_strain <= along.strain_limit))
    out << (out.tellp() > 0 ? "; " : "") << "strain up to " << along.max_strain
        << ", the yield strain " << along.strain_limit;
  return out.str();
}

bool same_place(const Configuration& a, const Configuration& b, double length) {
  const Eigen::Vector3d grasp_a(a.grasp.x1, a.grasp.x3, a.grasp.theta);
  const Eigen::Vector3d grasp_b(b.grasp.x1, b.grasp.x3, b.grasp.theta);
  const double tolerance = 1e-9 * std::max(length, 1.0);
  // Written as negations so that NaN fails.
  return !((grasp_a - grasp_b).cwiseAbs().maxCoeff() > tolerance) &&
         !((a.pose.translation - b.pose.translation).cwiseAbs().maxCoeff() > tolerance) &&
         !(rotation_distance(a.pose.rotation, b.pose.rotation) > 1e-9);
}

bool finite(const Configuration& c) {
  return std::isfinite(c.grasp.x1) && std::isfinite(c.grasp.x3) && std::isfinite(c.grasp.theta) &&
         c.pose.translation.allFinite() && c.pose.rotation.allFinite() && c.shape.allFinite();
}

// An equilibrium as the branch check follows it: its grasp, its shape and, for the elastica,
// the start wrench its trace integrates from.
struct BranchState {
  Grasp grasp;
  ControlPoints shape;
  StartWrench start;
};

// The equilibrium continued from `from` to grasp `to`, or none when it is not a converged, stable
// equilibrium.
using Continuation = std::function<std::optional<BranchState>(const BranchState&, const Grasp&)>;

// The branch check of one step (see validate_path): whether the equilibria a and b lie on one
// branch. `problem` says why not.
class BranchCheck {
 public:
  BranchCheck(Continuation continued, const PathRules& rules, double length, std::size_t& solves)
      : continued_(std::move(continued)),
        rules_(rules),
        tolerance_(rules.equilibrium_tolerance * length),
        solves_(solves) {}

  bool same_branch(const BranchState& a, const BranchState& b, int depth, std::string& problem) {
    // Shapes within the equilibrium tolerance are one equilibrium as far as any check can tell;
    // a jump stays larger than that however fine the grasp step.
    const double apart = max_control_point_distance(a.shape, b.shape);
    if (apart < tolerance_) return true;
    // Continuing either end to the other's grasp must reach the other's shape.
    const bool reversible = continues_to(a, b, "this waypoint's", "the next", problem) &&
                            continues_to(b, a, "the next waypoint's", "this", problem);
    if (reversible && apart <= 0.25 * rules_.resolution) return true;
    if (depth >= rules_.branch_depth) {
      if (reversible)
        problem = "the equilibrium moves by " + metres(apart) + " over a grasp step of 2^-" +
                  std::to_string(depth) + " of this step: a jump between the waypoints";
      else
        problem += " (over a grasp step of 2^-" + std::to_string(depth) + " of this step)";
      return false;
    }
    // The middle solved from either end: from a bifurcation (a plate pulled taut that starts to
    // buckle) the two ends may pick different equilibria there, and one continuous branch is
    // enough; past a fold neither joins the two halves.
    const Grasp gm = interpolate(a.grasp, b.grasp, 0.5);
    for (const BranchState* from : {&a, &b}) {
      const std::optional<BranchState> middle = continued_(*from, gm);
      ++solves_;
      if (!middle) {
        problem = "the equilibrium followed between the waypoints loses stability (a fold)";
        continue;
      }
      if (same_branch(a, *middle, depth + 1, problem) &&
          same_branch(*middle, b, depth + 1, problem))
        return true;
    }
    return false;
  }

 private:
  // The equilibrium continued from `from` to the grasp of `to` must be `to`.
  bool continues_to(const BranchState& from, const BranchState& to, const char* from_name,
                    const char* to_name, std::string& problem) {
    const std::optional<BranchState> continued = continued_(from, to.grasp);
    ++solves_;
    if (!continued) {
      problem = std::string("continuing ") + from_name + " equilibrium to " + to_name +
                " grasp gives no stable equilibrium (a fold between the waypoints)";
      return false;
    }
    const double off = max_control_point_distance(continued->shape, to.shape);
    if (off >= tolerance_) {
      problem = std::string("continuing ") + from_name + " equilibrium to " + to_name +
                " grasp ends " + metres(off) + " from " + to_name +
                " shape: the waypoints lie on different branches (a snap-through)";
      return false;
    }
    return true;
  }

  Continuation continued_;
  const PathRules& rules_;
  double tolerance_;
  std::size_t& solves_;
};

// What validate_path's checks ask of the plate's model.
struct PathModel {
  // The waypoint's own checks (its form, that it is a stable equilibrium of its grasp within
  // the elastic limits), problems reported through `problem`; its state for the branch checks
  // and self-distance for the steps, or none when its numbers cannot be computed with.
  std::function<std::optional<BranchState>(std::size_t, const Configuration&,
                                           const std::function<void(std::string)>&, PathReport&,
                                           double&)>
      check_waypoint;
  Continuation continued;
  std::function<BlendElasticBound(const ControlPoints&, const ControlPoints&)> along;
};

PathReport validate_with(const std::vector<Configuration>& waypoints, const Configuration& start,
                         const Configuration& goal, const Plate& plate, const PathModel& model,
                         const ConfigurationValidator& validator, const PathRules& rules) {
  const double length = plate.length;
  PathReport report;
  report.waypoints = waypoints.size();
  const auto problem = [&](std::size_t index, std::string what) {
    report.problems.push_back({index, std::move(what)});
  };
  if (waypoints.empty()) {
    problem(0, "the path has no waypoints");
    return report;
  }
  if (!same_place(waypoints.front(), start, length))
    problem(0, "the first waypoint is not the scene's start");
  if (!same_place(waypoints.back(), goal, length))
    problem(waypoints.size() - 1, "the last waypoint is not the scene's goal");

  CertificateOptions certificate;
  certificate.cap = certificate_cap(rules.resolution);
  // Per waypoint: its branch state when usable (its numbers can be computed with), margin,
  // self-distance.
  std::vector<std::optional<BranchState>> states(waypoints.size());
  std::vector<double> margin(waypoints.size(), ConfigurationValidator::kInvalid);
  std::vector<double> self(waypoints.size(), 0.0);
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Configuration& waypoint = waypoints[i];
    if (!finite(waypoint)) {
      problem(i, "has a value that is not a finite number");
      continue;
    }
    states[i] = model.check_waypoint(
        i, waypoint, [&](std::string what) { problem(i, std::move(what)); }, report, self[i]);
    if (!states[i]) continue;
    report.least_self_distance = std::min(report.least_self_distance, self[i]);
    margin[i] = validator.margin(waypoint, certificate.cap);
    if (!(margin[i] >= 0.0)) problem(i, "is not valid: " + validator.explain(waypoint));
  }

  std::size_t least_step = 0;
  double least_at = 0.0, least_margin = std::numeric_limits<double>::infinity();
  BranchCheck branch(model.continued, rules, length, report.branch_solves);
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    if (!states[i] || !states[i + 1]) continue;
    const Configuration& a = waypoints[i];
    const Configuration& b = waypoints[i + 1];
    const std::string step = "the step to waypoint " + std::to_string(i + 1) + " ";
    const double moved = largest_displacement(plate, a, b);
    report.largest_step = std::max(report.largest_step, moved);
    report.length += moved;
    const bool within_resolution = moved <= rules.resolution * (1.0 + 1e-9);
    if (!within_resolution)
      problem(i, step + "moves the plate up to " + metres(moved) + ", more than the resolution " +
                     metres(rules.resolution));

    if (margin[i] >= 0.0 && margin[i + 1] >= 0.0) {
      const MotionCertificate proof =
          certify_motion(plate, validator, a, margin[i], b, margin[i + 1], certificate);
      report.certificate_evaluations += proof.evaluations;
      if (!proof.certified) {
        const Configuration there = interpolate(a, b, proof.where);
        problem(i, step + (proof.invalid_sample
                               ? "is not valid at s = " + fraction(proof.where) + ": " +
                                     validator.explain(there)
                               : "cannot be certified: near s = " + fraction(proof.where) +
                                     " the plate may come " + metres(-proof.least_margin) +
                                     " closer to an obstacle than the clearance allows"));
      } else if (proof.least_margin < least_margin) {
        least_margin = proof.least_margin;
        least_step = i;
        least_at = proof.where;
      }
    }

    const double blend_self = blended_self_distance(a.shape, self[i], b.shape, self[i + 1]);
    report.least_self_distance = std::min(report.least_self_distance, blend_self);
    if (!(blend_self >= plate.thickness))
      problem(i, step + "may bring two parts of the plate within " + metres(blend_self) +
                     " of each other, less than its thickness (self-contact)");
    const BlendElasticBound along = model.along(a.shape, b.shape);
    if (!along.within)
      problem(i,
              step + "may leave the elastic limits between its waypoints: " + blend_excess(along));

    // A step already refused for its length is not followed along its branch: the check bisects
    // the grasp step, and over a long one it can take up to 4^branch_depth solves.
    std::string why;
    if (within_resolution && !branch.same_branch(*states[i], *states[i + 1], 0, why))
      problem(i, step + "does not stay on one equilibrium branch: " + why);
  }
  if (waypoints.size() == 1 && margin[0] >= 0.0) least_margin = margin[0];
  report.certified_clearance = rules.clearance + least_margin;
  report.certified_clearance_step = least_step;
  report.certified_clearance_at = least_at;
  std::stable_sort(
      report.problems.begin(), report.problems.end(),
      [](const PathProblem& x, const PathProblem& y) { return x.waypoint < y.waypoint; });
  return report;
}

}  // namespace

SolveOptions validation_solve_options(const Plate& plate) {
  SolveOptions options;
  options.quadrature = Quadrature::gauss_legendre;
  options.gauss_points = 2 * default_gauss_points(plate.control_points);
  return options;
}

PathReport validate_path(const std::vector<Configuration>& waypoints, const Configuration& start,
                         const Configuration& goal, const EquilibriumSolver& solver,
                         const ConfigurationValidator& validator, const PathRules& rules,
                         const EquilibriumSolver* branch_solver) {
  const Plate& plate = solver.plate();
  const double length = plate.length;
  const EquilibriumSolver& follower = branch_solver ? *branch_solver : solver;
  PathModel model;
  model.check_waypoint = [&](std::size_t, const Configuration& waypoint,
                             const std::function<void(std::string)>& problem, PathReport& report,
                             double& self) -> std::optional<BranchState> {
    if (waypoint.shape.cols() != plate.control_points) {
      problem("has " + std::to_string(waypoint.shape.cols()) + " control points, the plate " +
              std::to_string(plate.control_points));
      return std::nullopt;
    }
    ControlPoints fixed = waypoint.shape;
    apply_grasp(plate, waypoint.grasp, fixed);
    const double fixed_error = max_control_point_distance(fixed, waypoint.shape);
    if (!(fixed_error <= rules.grasp_tolerance * length))
      problem("its control points miss the grasp's fixed points by " + metres(fixed_error));

    const Equilibrium again = solver.solve(waypoint.grasp, waypoint.shape);
    const double drift = max_control_point_distance(again.control_points, waypoint.shape);
    report.largest_equilibrium_drift = std::max(report.largest_equilibrium_drift, drift);
    report.largest_energy = std::max(report.largest_energy, again.energy.total());
    if (!again.converged || !(drift < rules.equilibrium_tolerance * length))
      problem("is not an equilibrium: re-minimizing moves a control point by " + metres(drift));
    else if (!again.stable)
      problem("is not a stable equilibrium (the Hessian is not positive definite)");

    const ElasticCheck elastic = check_elastic_limits(plate, waypoint.grasp, waypoint.shape);
    self = elastic.self_distance;
    if (!elastic.admissible) problem("is outside the elastic limits: " + elastic.reason);
    return BranchState{waypoint.grasp, waypoint.shape, {}};
  };
  model.continued = [&](const BranchState& from, const Grasp& to) -> std::optional<BranchState> {
    const Equilibrium continued = follower.solve(to, from.shape, from.grasp);
    if (!continued.converged || !continued.stable) return std::nullopt;
    return BranchState{to, continued.control_points, {}};
  };
  model.along = [&](const ControlPoints& a, const ControlPoints& b) {
    return elastic_limits_along_blend(plate, a, b);
  };
  return validate_with(waypoints, start, goal, plate, model, validator, rules);
}

PathReport validate_elastica_path(const std::vector<Configuration>& waypoints,
                                  const std::vector<StartWrench>& starts,
                                  const Configuration& start, const Configuration& goal,
                                  const Plate& plate, double chordal_tolerance,
                                  const ConfigurationValidator& validator, const PathRules& rules) {
  const double length = plate.length;
  const Eigen::Index vertices = waypoints.empty() ? 0 : waypoints.front().shape.cols();
  const Eigen::Index segments = vertices - 1;
  std::optional<ElasticaSolver> solver;
  if (segments >= 2 && (segments & (segments - 1)) == 0) {
    // Twice the planner's RK4 steps: a shape that is an equilibrium only of the planner's
    // integration fails.
    ElasticaOptions options = elastica_shape_options(plate, static_cast<int>(segments));
    options.steps *= 2;
    solver.emplace(plate, options);
  }
  const int shape_segments = static_cast<int>(segments);
  PathModel model;
  model.check_waypoint = [&](std::size_t i, const Configuration& waypoint,
                             const std::function<void(std::string)>& problem, PathReport& report,
                             double& self) -> std::optional<BranchState> {
    if (!solver || waypoint.shape.cols() != vertices) {
      problem("has a midline of " + std::to_string(waypoint.shape.cols()) +
              " vertices: every waypoint's must have the same 2^k + 1 (k >= 1)");
      return std::nullopt;
    }
    const bool given = i < starts.size();
    if (given && !(std::isfinite(starts[i].curvature) && starts[i].force.allFinite())) {
      problem("has an elastica start curvature or force that is not a finite number");
      return std::nullopt;
    }
    const double coarse = polyline_shape_error(plate, vertices);
    if (!(coarse <= chordal_tolerance))
      problem("its midline of " + std::to_string(vertices) + " vertices may be " + metres(coarse) +
              " from its elastica, more than the mesh tolerance " + metres(chordal_tolerance));
    const Eigen::Vector2d end(waypoint.grasp.x1, waypoint.grasp.x3);
    const double end_error =
        std::max(waypoint.shape.col(0).norm(), (waypoint.shape.col(vertices - 1) - end).norm());
    if (!(end_error <= rules.grasp_tolerance * length))
      problem("its midline misses the grasped edges by " + metres(end_error));

    const ElasticaSolution again =
        given ? continued_elastica(*solver, waypoint.grasp, starts[i])
              : continued_elastica(*solver, waypoint.grasp, waypoint.shape);
    const double drift =
        again.converged
            ? max_control_point_distance(elastica_shape(again, shape_segments), waypoint.shape)
            : std::numeric_limits<double>::infinity();
    report.largest_equilibrium_drift = std::max(report.largest_equilibrium_drift, drift);
    report.largest_energy = std::max(report.largest_energy, again.energy);
    if (!(drift < rules.equilibrium_tolerance * length))
      problem("is not an equilibrium: the elastica shot from its start wrench ends " +
              metres(drift) + " from its midline");
    else if (!again.stable)
      problem("is not a stable equilibrium (the elastica has a conjugate point)");
    else if (again.self_crossing)
      problem("its elastica crosses itself");

    const ElasticCheck elastic = check_elastica_limits(plate, again);
    self = std::min(elastic.self_distance, shape_self_distance(plate, waypoint.shape));
    if (!elastic.admissible)
      problem("is outside the elastic limits: " + elastic.reason);
    else if (!(self >= plate.thickness))
      problem("its midline may come within " + metres(self) + " of itself (self-contact)");
    return BranchState{waypoint.grasp, waypoint.shape, {again.curvature[0], again.force}};
  };
  model.continued = [&](const BranchState& from, const Grasp& to) -> std::optional<BranchState> {
    const ElasticaSolution continued = continued_elastica(*solver, to, from.start);
    if (!continued.converged || !continued.stable || continued.self_crossing) return std::nullopt;
    return BranchState{
        to, elastica_shape(continued, shape_segments), {continued.curvature[0], continued.force}};
  };
  model.along = [&](const ControlPoints& a, const ControlPoints& b) {
    return elastica_limits_along_blend(plate, a, b);
  };
  return validate_with(waypoints, start, goal, plate, model, validator, rules);
}

}  // namespace fprm
