#include "fprm/planning/path_validator.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fprm/mechanics/elastic_limits.hpp"
#include "fprm/mechanics/elastic_limits_along_blend.hpp"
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

// The branch check of one step (see validate_path): whether the equilibria a and b of grasps
// ga and gb lie on one branch. `problem` says why not.
class BranchCheck {
 public:
  BranchCheck(const EquilibriumSolver& solver, const PathRules& rules, std::size_t& solves)
      : solver_(solver),
        rules_(rules),
        tolerance_(rules.equilibrium_tolerance * solver.plate().length),
        solves_(solves) {}

  bool same_branch(const Grasp& ga, const ControlPoints& a, const Grasp& gb, const ControlPoints& b,
                   int depth, std::string& problem) {
    // Shapes within the equilibrium tolerance are one equilibrium as far as any check can tell;
    // a jump stays larger than that however fine the grasp step.
    if (max_control_point_distance(a, b) < tolerance_) return true;
    // Continuing either end to the other's grasp must reach the other's shape.
    const bool reversible = continues_to(ga, a, gb, b, "this waypoint's", "the next", problem) &&
                            continues_to(gb, b, ga, a, "the next waypoint's", "this", problem);
    if (reversible && max_control_point_distance(a, b) <= 0.25 * rules_.resolution) return true;
    if (depth >= rules_.branch_depth) {
      if (reversible)
        problem = "the equilibrium moves by " + metres(max_control_point_distance(a, b)) +
                  " over a grasp step of 2^-" + std::to_string(depth) +
                  " of this step: a jump between the waypoints";
      else
        problem += " (over a grasp step of 2^-" + std::to_string(depth) + " of this step)";
      return false;
    }
    // The middle solved from either end: from a bifurcation (a plate pulled taut that starts to
    // buckle) the two ends may pick different equilibria there, and one continuous branch is
    // enough; past a fold neither joins the two halves.
    const Grasp gm = interpolate(ga, gb, 0.5);
    for (const ControlPoints* from : {&a, &b}) {
      const Equilibrium middle = solver_.solve(gm, *from, from == &a ? ga : gb);
      ++solves_;
      if (!middle.converged || !middle.stable) {
        problem = "the equilibrium followed between the waypoints loses stability (a fold)";
        continue;
      }
      if (same_branch(ga, a, gm, middle.control_points, depth + 1, problem) &&
          same_branch(gm, middle.control_points, gb, b, depth + 1, problem))
        return true;
    }
    return false;
  }

 private:
  // The equilibrium continued from `from` (at grasp gf) to grasp gt must be `to`.
  bool continues_to(const Grasp& gf, const ControlPoints& from, const Grasp& gt,
                    const ControlPoints& to, const char* from_name, const char* to_name,
                    std::string& problem) {
    const Equilibrium continued = solver_.solve(gt, from, gf);
    ++solves_;
    if (!continued.converged || !continued.stable) {
      problem = std::string("continuing ") + from_name + " equilibrium to " + to_name +
                " grasp gives no stable equilibrium (a fold between the waypoints)";
      return false;
    }
    const double off = max_control_point_distance(continued.control_points, to);
    if (off >= tolerance_) {
      problem = std::string("continuing ") + from_name + " equilibrium to " + to_name +
                " grasp ends " + metres(off) + " from " + to_name +
                " shape: the waypoints lie on different branches (a snap-through)";
      return false;
    }
    return true;
  }

  const EquilibriumSolver& solver_;
  const PathRules& rules_;
  double tolerance_;
  std::size_t& solves_;
};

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
  // Per waypoint: usable (its numbers can be computed with), margin, self-distance.
  std::vector<bool> usable(waypoints.size(), false);
  std::vector<double> margin(waypoints.size(), ConfigurationValidator::kInvalid);
  std::vector<double> self(waypoints.size(), 0.0);
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const Configuration& waypoint = waypoints[i];
    if (waypoint.shape.cols() != plate.control_points) {
      problem(i, "has " + std::to_string(waypoint.shape.cols()) + " control points, the plate " +
                     std::to_string(plate.control_points));
      continue;
    }
    if (!finite(waypoint)) {
      problem(i, "has a value that is not a finite number");
      continue;
    }
    usable[i] = true;
    ControlPoints fixed = waypoint.shape;
    apply_grasp(plate, waypoint.grasp, fixed);
    const double fixed_error = max_control_point_distance(fixed, waypoint.shape);
    if (!(fixed_error <= rules.grasp_tolerance * length))
      problem(i, "its control points miss the grasp's fixed points by " + metres(fixed_error));

    const Equilibrium again = solver.solve(waypoint.grasp, waypoint.shape);
    const double drift = max_control_point_distance(again.control_points, waypoint.shape);
    report.largest_equilibrium_drift = std::max(report.largest_equilibrium_drift, drift);
    report.largest_energy = std::max(report.largest_energy, again.energy.total());
    if (!again.converged || !(drift < rules.equilibrium_tolerance * length))
      problem(i, "is not an equilibrium: re-minimizing moves a control point by " + metres(drift));
    else if (!again.stable)
      problem(i, "is not a stable equilibrium (the Hessian is not positive definite)");

    const ElasticCheck elastic = check_elastic_limits(plate, waypoint.grasp, waypoint.shape);
    self[i] = elastic.self_distance;
    report.least_self_distance = std::min(report.least_self_distance, elastic.self_distance);
    if (!elastic.admissible) problem(i, "is outside the elastic limits: " + elastic.reason);
    margin[i] = validator.margin(waypoint, certificate.cap);
    if (!(margin[i] >= 0.0)) problem(i, "is not valid: " + validator.explain(waypoint));
  }

  std::size_t least_step = 0;
  double least_at = 0.0, least_margin = std::numeric_limits<double>::infinity();
  BranchCheck branch(branch_solver ? *branch_solver : solver, rules, report.branch_solves);
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    if (!usable[i] || !usable[i + 1]) continue;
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
    const BlendElasticBound along = elastic_limits_along_blend(plate, a.shape, b.shape);
    if (!along.within)
      problem(i,
              step + "may leave the elastic limits between its waypoints: " + blend_excess(along));

    // A step already refused for its length is not followed along its branch: the check bisects
    // the grasp step, and over a long one it can take up to 4^branch_depth solves.
    std::string why;
    if (within_resolution && !branch.same_branch(a.grasp, a.shape, b.grasp, b.shape, 0, why))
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

}  // namespace fprm
