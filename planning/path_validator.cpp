#include "fprm/planning/path_validator.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

#include <tbb/parallel_for.h>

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
  BranchCheck(const Continuation& continued, const PathRules& rules, double length)
      : continued_(continued), rules_(rules), tolerance_(rules.equilibrium_tolerance * length) {}

  /// Equilibria solved so far.
  std::size_t solves() const { return solves_; }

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

  const Continuation& continued_;
  const PathRules& rules_;
  double tolerance_;
  std::size_t solves_ = 0;
};

// What a waypoint's own checks measure, for the report and the steps' checks.
struct WaypointFigures {
  double self_distance = 0.0;      // m, the waypoint's self-distance bound
  double equilibrium_drift = 0.0;  // m, PathReport::largest_equilibrium_drift of this waypoint
  double energy = 0.0;             // J
};

// What validate_path's checks ask of the plate's model. Every member is called from several
// threads at once.
struct PathModel {
  // The waypoint's own checks (its form, that it is a stable equilibrium of its grasp within
  // the elastic limits), problems reported through `problem`; its state for the branch checks,
  // or none when its numbers cannot be computed with.
  std::function<std::optional<BranchState>(
      std::size_t, const Configuration&, const std::function<void(std::string)>&, WaypointFigures&)>
      check_waypoint;
  Continuation continued;
  std::function<BlendElasticBound(const ControlPoints&, const ControlPoints&)> along;
};

// What the checks of one waypoint, or of the step from it, found.
struct IndexFindings {
  std::vector<std::string> problems;
  // The waypoint's:
  std::optional<BranchState> state;  // when its numbers can be computed with
  double margin = ConfigurationValidator::kInvalid;
  WaypointFigures figures;
  // The step's:
  double moved = 0.0;
  bool certified = false;  // and then its least margin and where along the step
  double least_margin = 0.0, least_at = 0.0;
  double blend_self = std::numeric_limits<double>::infinity();
  std::size_t certificate_evaluations = 0, branch_solves = 0;
};

// The checks of waypoint i, into `out`.
void find_waypoint_problems(std::size_t i, const Configuration& waypoint, const PathModel& model,
                            const ConfigurationValidator& validator,
                            const CertificateOptions& certificate, IndexFindings& out) {
  if (!finite(waypoint)) {
    out.problems.push_back("has a value that is not a finite number");
    return;
  }
  out.state = model.check_waypoint(
      i, waypoint, [&](std::string what) { out.problems.push_back(std::move(what)); }, out.figures);
  if (!out.state) return;
  out.margin = validator.margin(waypoint, certificate.cap);
  if (!(out.margin >= 0.0)) out.problems.push_back("is not valid: " + validator.explain(waypoint));
}

// The checks of the step from waypoint a (findings `at_a`) to b (`at_b`), into at_a.
void find_step_problems(std::size_t i, const Configuration& a, const Configuration& b,
                        const IndexFindings& at_b, const Plate& plate, const PathModel& model,
                        const ConfigurationValidator& validator,
                        const CertificateOptions& certificate, const PathRules& rules,
                        IndexFindings& at_a) {
  const auto problem = [&](std::string what) { at_a.problems.push_back(std::move(what)); };
  const std::string step = "the step to waypoint " + std::to_string(i + 1) + " ";
  at_a.moved = largest_displacement(plate, a, b);
  const bool within_resolution = at_a.moved <= rules.resolution * (1.0 + 1e-9);
  if (!within_resolution)
    problem(step + "moves the plate up to " + metres(at_a.moved) + ", more than the resolution " +
            metres(rules.resolution));

  if (at_a.margin >= 0.0 && at_b.margin >= 0.0) {
    const MotionCertificate proof =
        certify_motion(plate, validator, a, at_a.margin, b, at_b.margin, certificate);
    at_a.certificate_evaluations = proof.evaluations;
    at_a.certified = proof.certified;
    at_a.least_margin = proof.least_margin;
    at_a.least_at = proof.where;
    if (!proof.certified) {
      const Configuration there = interpolate(a, b, proof.where);
      problem(step + (proof.invalid_sample
                          ? "is not valid at s = " + fraction(proof.where) + ": " +
                                validator.explain(there)
                          : "cannot be certified: near s = " + fraction(proof.where) +
                                " the plate may come " + metres(-proof.least_margin) +
                                " closer to an obstacle than the clearance allows"));
    }
  }

  at_a.blend_self = blended_self_distance(a.shape, at_a.figures.self_distance, b.shape,
                                          at_b.figures.self_distance);
  if (!(at_a.blend_self >= plate.thickness))
    problem(step + "may bring two parts of the plate within " + metres(at_a.blend_self) +
            " of each other, less than its thickness (self-contact)");
  const BlendElasticBound along = model.along(a.shape, b.shape);
  if (!along.within)
    problem(step + "may leave the elastic limits between its waypoints: " + blend_excess(along));

  // A step already refused for its length is not followed along its branch: the check bisects
  // the grasp step, and over a long one it can take up to 4^branch_depth solves.
  std::string why;
  BranchCheck branch(model.continued, rules, plate.length);
  if (within_resolution && !branch.same_branch(*at_a.state, *at_b.state, 0, why))
    problem(step + "does not stay on one equilibrium branch: " + why);
  at_a.branch_solves = branch.solves();
}

// The waypoints' and the steps' checks are independent of each other: they run in parallel
// (within the caller's tbb::global_control) into findings per index, merged in index order, so
// the report is the same whatever the number of threads.
PathReport validate_with(const std::vector<Configuration>& waypoints, const Configuration& start,
                         const Configuration& goal, const Plate& plate, const PathModel& model,
                         const ConfigurationValidator& validator, const PathRules& rules) {
  const double length = plate.length;
  PathReport report;
  report.waypoints = waypoints.size();
  if (waypoints.empty()) {
    report.problems.push_back({0, "the path has no waypoints"});
    return report;
  }
  const std::size_t count = waypoints.size();
  std::vector<IndexFindings> findings(count);
  const bool start_missed = !same_place(waypoints.front(), start, length);
  const bool goal_missed = !same_place(waypoints.back(), goal, length);

  CertificateOptions certificate;
  certificate.cap = certificate_cap(rules.resolution);
  tbb::parallel_for(std::size_t{0}, count, [&](std::size_t i) {
    find_waypoint_problems(i, waypoints[i], model, validator, certificate, findings[i]);
  });
  tbb::parallel_for(std::size_t{0}, count - 1, [&](std::size_t i) {
    if (findings[i].state && findings[i + 1].state)
      find_step_problems(i, waypoints[i], waypoints[i + 1], findings[i + 1], plate, model,
                         validator, certificate, rules, findings[i]);
  });

  std::size_t least_step = 0;
  double least_at = 0.0, least_margin = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < count; ++i) {
    IndexFindings& at = findings[i];
    if (i == 0 && start_missed)
      report.problems.push_back({i, "the first waypoint is not the scene's start"});
    if (i + 1 == count && goal_missed)
      report.problems.push_back({i, "the last waypoint is not the scene's goal"});
    for (std::string& what : at.problems) report.problems.push_back({i, std::move(what)});
    if (!at.state) continue;
    report.largest_equilibrium_drift =
        std::max(report.largest_equilibrium_drift, at.figures.equilibrium_drift);
    report.largest_energy = std::max(report.largest_energy, at.figures.energy);
    report.least_self_distance =
        std::min({report.least_self_distance, at.figures.self_distance, at.blend_self});
    report.largest_step = std::max(report.largest_step, at.moved);
    report.length += at.moved;
    report.certificate_evaluations += at.certificate_evaluations;
    report.branch_solves += at.branch_solves;
    if (at.certified && at.least_margin < least_margin) {
      least_margin = at.least_margin;
      least_step = i;
      least_at = at.least_at;
    }
  }
  if (count == 1 && findings[0].margin >= 0.0) least_margin = findings[0].margin;
  report.certified_clearance = rules.clearance + least_margin;
  report.certified_clearance_step = least_step;
  report.certified_clearance_at = least_at;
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
                             const std::function<void(std::string)>& problem,
                             WaypointFigures& figures) -> std::optional<BranchState> {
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
    figures.equilibrium_drift = drift;
    figures.energy = again.energy.total();
    if (!again.converged || !(drift < rules.equilibrium_tolerance * length))
      problem("is not an equilibrium: re-minimizing moves a control point by " + metres(drift));
    else if (!again.stable)
      problem("is not a stable equilibrium (the Hessian is not positive definite)");

    const ElasticCheck elastic = check_elastic_limits(plate, waypoint.grasp, waypoint.shape);
    figures.self_distance = elastic.self_distance;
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
                             const std::function<void(std::string)>& problem,
                             WaypointFigures& figures) -> std::optional<BranchState> {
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
    figures.equilibrium_drift = drift;
    figures.energy = again.energy;
    if (!(drift < rules.equilibrium_tolerance * length))
      problem("is not an equilibrium: the elastica shot from its start wrench ends " +
              metres(drift) + " from its midline");
    else if (!again.stable)
      problem("is not a stable equilibrium (the elastica has a conjugate point)");
    else if (again.self_crossing)
      problem("its elastica crosses itself");

    const ElasticCheck elastic = check_elastica_limits(plate, again);
    figures.self_distance =
        std::min(elastic.self_distance, shape_self_distance(plate, waypoint.shape));
    if (!elastic.admissible)
      problem("is outside the elastic limits: " + elastic.reason);
    else if (!(figures.self_distance >= plate.thickness))
      problem("its midline may come within " + metres(figures.self_distance) +
              " of itself (self-contact)");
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
