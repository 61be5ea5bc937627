// fprm solve: one equilibrium of the plate under a grasp (paper section 2.5), with its energy,
// elastic-limit check (section 3.1) and stability.

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "apps/flag_values.hpp"
#include "fprm/api/solve_plate.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/equilibrium_json.hpp"
#include "fprm/io/plate_file.hpp"

namespace fprm::cli {

namespace {

// A million midline points is a 50 MB JSON curve, far finer than any plot needs.
constexpr int kMaxSamples = 1'000'000;

struct SolveFlags {
  std::string plate_file;
  std::vector<double> grasp;
  int control_points = 0;
  std::string method = "newton";
  std::string quadrature = "gauss";
  int samples = 101;
  int max_iterations = 0;
  bool json = false;
};

// The keys of the elastic-limit check, the same for either model.
nlohmann::json limits_json(const ElasticCheck& check) {
  return {{"max_strain", check.max_strain},
          {"strain_limit", check.strain_limit},
          {"max_curvature", check.max_curvature},
          {"curvature_limit", check.curvature_limit},
          {"reachable", check.reachable},
          {"admissible", check.admissible},
          {"reason", check.reason}};
}

nlohmann::json to_json(const PlateSpec& spec, const Equilibrium& result, const ElasticCheck& check,
                       const std::string& method, const std::string& quadrature, int samples,
                       const std::string& warning) {
  const BezierCurve curve(result.control_points);
  nlohmann::json midline = nlohmann::json::array();
  for (int j = 0; j < samples; ++j) {
    const Eigen::Vector2d point = curve.evaluate(static_cast<double>(j) / (samples - 1));
    midline.push_back({point.x(), 0.0, point.y()});
  }
  nlohmann::json out = {
      {"grasp", grasp_to_json(result.grasp)},
      {"control_points", control_points_to_json(result.control_points)},
      {"curve", midline},
      {"energy", result.energy.total()},
      {"bending_energy", result.energy.bending},
      {"stretching_energy", result.energy.stretching},
      {"stretching_share", stretching_share(result.energy)},
      {"stable", result.stable},
      {"min_hessian_eigenvalue", result.min_hessian_eigenvalue},
      {"converged", result.converged},
      {"iterations", result.iterations},
      {"gradient_norm", result.gradient_norm},
      {"model",
       {{"control_points", spec.plate.control_points},
        {"control_points_chosen_by", spec.control_points_given ? "input" : "fprm"},
        {"method", method},
        {"quadrature", quadrature}}},
      {"locking_suspected", !warning.empty()},
      {"warnings", warning.empty() ? nlohmann::json::array() : nlohmann::json::array({warning})}};
  out.update(limits_json(check));
  return out;
}

void print_summary(std::ostream& out, const PlateSpec& spec, const Equilibrium& result,
                   const ElasticCheck& check, const std::string& quadrature) {
  const Plate& plate = spec.plate;
  out << std::setprecision(6);
  out << "grasp        x1 = " << result.grasp.x1 << " m, x3 = " << result.grasp.x3
      << " m, theta = " << result.grasp.theta << " rad\n";
  out << "model        " << plate.control_points << " control points"
      << (spec.control_points_given ? "" : " (chosen by fprm for this plate)")
      << ", energy quadrature " << quadrature << "\n";
  out << "energy       " << result.energy.total() << " J (bending " << result.energy.bending
      << " J, stretching " << result.energy.stretching << " J, "
      << 100.0 * stretching_share(result.energy) << " % stretching)\n";
  out << "strain       max " << check.max_strain << " (limit " << check.strain_limit << ")\n";
  out << "curvature    max " << check.max_curvature << " 1/m (limit " << check.curvature_limit
      << " 1/m)\n";
  out << "solver       " << (result.converged ? "converged" : "NOT converged") << " in "
      << result.iterations << " iterations; " << (result.stable ? "stable" : "NOT stable")
      << " (smallest Hessian eigenvalue " << result.min_hessian_eigenvalue << ")\n";
  out << "verdict      " << (check.admissible ? "admissible" : "NOT admissible: " + check.reason)
      << "\n";
  out << "control points [x1, x3] (m):\n";
  for (Eigen::Index i = 0; i < result.control_points.cols(); ++i)
    out << "  P" << i << " = [" << result.control_points(0, i) << ", "
        << result.control_points(1, i) << "]\n";
}

// The elastica's midline at `samples` points of equal arc length: its equilibrium traced again
// with a step count that puts a node at each of them.
nlohmann::json elastica_curve(const Plate& plate, const ElasticaSolution& e, int samples) {
  const int per_sample = (ElasticaOptions{}.steps + samples - 2) / (samples - 1);
  ElasticaOptions options;
  options.steps = std::max(16, per_sample * (samples - 1));
  const int stride = options.steps / (samples - 1);
  const ElasticaSolution fine = ElasticaSolver(plate, options).integrate(e.curvature[0], e.force);
  nlohmann::json midline = nlohmann::json::array();
  for (int j = 0; j < samples; ++j)
    midline.push_back({fine.nodes(0, j * stride), 0.0, fine.nodes(1, j * stride)});
  return midline;
}

nlohmann::json elastica_json(const PlateSpec& spec, const SolvedShape& shape, int samples) {
  const ElasticaSolution& e = *shape.elastica;
  const ElasticCheck check = stability_verdict(shape.equilibrium, shape.elastic);
  nlohmann::json out = {
      {"grasp", grasp_to_json(shape.equilibrium.grasp)},
      {"control_points", control_points_to_json(shape.equilibrium.control_points)},
      {"curve", elastica_curve(spec.plate, e, samples)},
      {"energy", e.energy},
      {"bending_energy", e.energy},
      {"stretching_energy", 0.0},
      {"stretching_share", 0.0},
      {"stable", e.stable},
      {"min_hessian_eigenvalue", nullptr},
      {"conjugate_points", e.conjugate_points},
      {"converged", e.converged},
      {"iterations", e.iterations},
      {"gradient_norm", nullptr},
      {"start_curvature", e.curvature[0]},
      {"force", {e.force.x(), e.force.y()}},
      {"end_moment", e.end_moment},
      {"model",
       {{"name", "elastica"},
        {"steps", e.nodes.cols() - 1},
        {"control_points", spec.plate.control_points},
        {"control_points_chosen_by", spec.control_points_given ? "input" : "fprm"}}},
      {"locking_suspected", false},
      {"warnings", nlohmann::json::array()}};
  out.update(limits_json(check));
  return out;
}

void print_elastica_summary(std::ostream& out, const PlateSpec& spec, const SolvedShape& shape) {
  const ElasticaSolution& e = *shape.elastica;
  const ElasticCheck check = stability_verdict(shape.equilibrium, shape.elastic);
  out << std::setprecision(6);
  out << "grasp        x1 = " << e.grasp.x1 << " m, x3 = " << e.grasp.x3
      << " m, theta = " << e.grasp.theta << " rad\n";
  out << "model        exact elastica (shooting, RK4 over " << e.nodes.cols() - 1
      << " steps); control points below: its " << spec.plate.control_points
      << "-point Bezier fit\n";
  out << "energy       " << e.energy << " J (all bending: the elastica is inextensible)\n";
  out << "strain       max " << check.max_strain << " (limit " << check.strain_limit << ")\n";
  out << "curvature    max " << check.max_curvature << " 1/m (limit " << check.curvature_limit
      << " 1/m)\n";
  out << "solver       " << (e.converged ? "converged" : "NOT converged") << " in " << e.iterations
      << " shooting iterations; " << (e.stable ? "stable" : "NOT stable") << " ("
      << e.conjugate_points << " conjugate points)\n";
  out << "end wrench   force [" << e.force.x() << ", " << e.force.y() << "] N, moment "
      << e.end_moment << " N m\n";
  out << "verdict      " << (check.admissible ? "admissible" : "NOT admissible: " + check.reason)
      << "\n";
  out << "control points [x1, x3] (m):\n";
  const ControlPoints& points = shape.equilibrium.control_points;
  for (Eigen::Index i = 0; i < points.cols(); ++i)
    out << "  P" << i << " = [" << points(0, i) << ", " << points(1, i) << "]\n";
}

// The Bézier solver's flags mean nothing to the elastica: refused rather than ignored.
void require_bezier_flags(const SolveFlags& flags) {
  const auto refuse = [](const std::string& flag, const std::string& value) {
    throw InputError("", flag, value,
                     "applies to the bezier model only, and the plate's model is elastica");
  };
  if (flags.method != "newton") refuse("--method", flags.method);
  if (flags.quadrature != "gauss") refuse("--quadrature", flags.quadrature);
  if (flags.max_iterations != 0) refuse("--max-iterations", std::to_string(flags.max_iterations));
}

int run_elastica_solve(const SolveFlags& flags, const PlateSpec& spec, const Grasp& grasp) {
  require_bezier_flags(flags);
  const SolvedShape shape = solve_model_shape(spec.plate, grasp);
  if (flags.json)
    std::cout << elastica_json(spec, shape, flags.samples).dump(2) << "\n";
  else
    print_elastica_summary(std::cout, spec, shape);
  const ElasticaSolution& e = *shape.elastica;
  if (!e.converged || !e.stable) {
    std::cerr << "fprm: " << stability_verdict(shape.equilibrium, shape.elastic).reason << "\n";
    return exit_code::no_equilibrium;
  }
  return shape.elastic.admissible ? exit_code::ok : exit_code::not_admissible;
}

int run_solve(const SolveFlags& flags) {
  PlateSpec spec = read_plate_file(flags.plate_file);
  if (flags.control_points != 0) {
    require_count("--control-points", flags.control_points, 5, kMaxControlPoints);
    spec.plate.control_points = flags.control_points;
    spec.control_points_given = true;
  }
  require_count("--samples", flags.samples, 2, kMaxSamples);
  const Grasp grasp = grasp_flag(flags.grasp);
  if (spec.plate.model == PlateModel::elastica) return run_elastica_solve(flags, spec, grasp);

  SolveOptions options;
  options.method = flags.method == "cg" ? Minimizer::conjugate_gradient : Minimizer::newton;
  options.quadrature =
      flags.quadrature == "simpson" ? Quadrature::simpson : Quadrature::gauss_legendre;
  if (flags.max_iterations < 0)
    throw InputError("", "--max-iterations", std::to_string(flags.max_iterations),
                     "must be at least 1 (or 0 for the default)");
  options.max_iterations = flags.max_iterations;
  const PlateSolution solution = solve_plate(spec, grasp, options);
  const Equilibrium& result = solution.equilibrium;
  const ElasticCheck& check = solution.check;
  const std::string& warning = solution.warning;
  const std::string& quadrature = solution.quadrature;
  if (flags.json) {
    std::cout
        << to_json(spec, result, check, flags.method, quadrature, flags.samples, warning).dump(2)
        << "\n";
  } else {
    print_summary(std::cout, spec, result, check, quadrature);
  }
  if (!warning.empty()) std::cerr << "fprm: warning: " << warning << "\n";
  if (!result.converged || !result.stable) {
    std::cerr << "fprm: " << check.reason << "\n";
    return exit_code::no_equilibrium;
  }
  return check.admissible ? exit_code::ok : exit_code::not_admissible;
}

}  // namespace

void add_solve_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<SolveFlags>();
  CLI::App* command = app.add_subcommand(
      "solve",
      "Compute one equilibrium of the plate under a grasp (exit 0 admissible, 4 outside "
      "the elastic limits, 6 no stable equilibrium found, 2 bad input)");
  command->add_option("--plate", flags->plate_file, "Plate JSON file, or a scene file")
      ->required()
      ->check(CLI::ExistingFile);
  command->add_option("--grasp", flags->grasp, "Second edge: X1 X3 (m) and THETA (rad)")
      ->required()
      ->expected(3)
      ->allow_extra_args(false);
  command->add_option("--control-points", flags->control_points,
                      "Number of Bezier control points n+1 (>= 5); overrides the file");
  command
      ->add_option("--method", flags->method,
                   "newton (default: fprm's stable Newton) or cg (the paper's conjugate "
                   "gradient)")
      ->check(CLI::IsMember({"newton", "cg"}));
  command
      ->add_option("--quadrature", flags->quadrature,
                   "gauss (default: fprm's Gauss-Legendre rule, converged on tight bends) or "
                   "simpson (the paper's rule)")
      ->check(CLI::IsMember({"gauss", "simpson"}));
  command->add_option("--samples", flags->samples, "Midline points in the JSON 'curve' (101)");
  command->add_option("--max-iterations", flags->max_iterations,
                      "Iteration cap of the solver (0: default, 200 Newton / 200000 CG)");
  command->add_flag("--json", flags->json, "Print one JSON object instead of a summary");
  command->callback([flags, &action] { action = [flags] { return run_solve(*flags); }; });
}

}  // namespace fprm::cli
