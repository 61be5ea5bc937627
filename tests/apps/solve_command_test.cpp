// fprm solve as a user runs it: exit codes, JSON keys of the contract, clear errors.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/apps/cli_runner.hpp"

namespace fprm {
namespace {

const std::string kBelt = std::string(FPRM_MESHES_DIR) + "/plates/spring_steel_belt.json";

TEST(SolveCommand, JsonHasEveryContractKeyAndAnAdmissibleBuckledBelt) {
  const auto run = test::run_fprm("solve --plate " + kBelt + " --grasp 0.45 0 0 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  for (const char* key :
       {"grasp", "control_points", "curve", "energy", "bending_energy", "stretching_energy",
        "max_strain", "max_curvature", "curvature_limit", "admissible", "stable",
        "min_hessian_eigenvalue", "converged", "iterations"})
    EXPECT_TRUE(json.contains(key)) << key;
  EXPECT_TRUE(json["admissible"].get<bool>());
  EXPECT_TRUE(json["stable"].get<bool>());
  EXPECT_EQ(json["curve"].size(), 101u);
  // Buckled under 10 % end-shortening: the midpoint of the midline is well off the x1 axis.
  EXPECT_GT(std::abs(json["curve"][50][2].get<double>()), 0.05);
  const auto& points = json["control_points"];
  EXPECT_EQ(points.size(), static_cast<size_t>(json["model"]["control_points"].get<int>()));
  EXPECT_DOUBLE_EQ(points.back()[0].get<double>(), 0.45);
}

TEST(SolveCommand, TooTightABendIsSolvedButNotAdmissible) {
  // An arc of curvature 6 1/m on a 4 mm spring-steel plate: its limit 2 eps_max / h is 3 1/m.
  const std::string plate = test::temp_file(
      "thick.json",
      R"({"length": 0.5, "width": 0.06, "thickness": 0.004, "material": "spring_steel"})");
  const double k = 6.0, length = 0.5;
  const std::string grasp = std::to_string(std::sin(k * length) / k) + " " +
                            std::to_string((1 - std::cos(k * length)) / k) + " " +
                            std::to_string(k * length);
  const auto run = test::run_fprm("solve --plate " + plate + " --grasp " + grasp + " --json");
  EXPECT_EQ(run.exit_code, 4) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_FALSE(json["admissible"].get<bool>());
  EXPECT_NE(json["reason"].get<std::string>().find("curvature"), std::string::npos);
}

// The paper's whole variant (8 control points, conjugate gradient, Simpson) is one command away,
// and the JSON says which rule solved it.
TEST(SolveCommand, ThePaperVariantIsSelectableAndNamed) {
  const auto paper = test::run_fprm("solve --plate " + kBelt +
                                    " --grasp 0.4 0.05 0.5 --control-points 8 --method cg "
                                    "--quadrature simpson --json");
  ASSERT_EQ(paper.exit_code, 0) << paper.err;
  const auto model = nlohmann::json::parse(paper.out)["model"];
  EXPECT_EQ(model["method"], "cg");
  EXPECT_EQ(model["quadrature"], "simpson 96");
  const auto ours = test::run_fprm("solve --plate " + kBelt + " --grasp 0.4 0.05 0.5 --json");
  ASSERT_EQ(ours.exit_code, 0) << ours.err;
  EXPECT_EQ(nlohmann::json::parse(ours.out)["model"]["quadrature"], "gauss-legendre 48");
  EXPECT_EQ(test::run_fprm("solve --plate " + kBelt + " --grasp 0.4 0 0 --quadrature trapezoid")
                .exit_code,
            2);
}

TEST(SolveCommand, ThePaperModelWarnsAboutLocking) {
  const auto run =
      test::run_fprm("solve --plate " + kBelt + " --grasp 0.4 0.05 0.5 --control-points 8 --json");
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_TRUE(json["locking_suspected"].get<bool>());
  EXPECT_NE(run.err.find("locking"), std::string::npos);
}

// 1 m x 0.1 m x 1 mm steel (E 200 GPa, nu 0.3) compressed to 0.3 L: the stable buckle, not the
// self-crossing loop of lower energy.
const std::string kSteelStrip = R"({"length": 1.0, "width": 0.1, "thickness": 0.001,
    "youngs_modulus": 2e11, "poisson_ratio": 0.3, "yield_strain": 0.01})";

TEST(SolveCommand, ACompressiveGraspGivesTheStableBuckle) {
  const std::string plate = test::temp_file("steel_strip.json", kSteelStrip);
  const auto run = test::run_fprm("solve --plate " + plate + " --grasp 0.3 0 0 --json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const auto json = nlohmann::json::parse(run.out);
  EXPECT_TRUE(json["converged"].get<bool>());
  EXPECT_TRUE(json["stable"].get<bool>());
  EXPECT_TRUE(json["admissible"].get<bool>());
  // The exact elastica's midpoint is 0.3997 L above the x1 axis (elliptic integrals: k = 0.7902).
  EXPECT_NEAR(json["curve"][50][2].get<double>(), 0.3997, 0.015);
  // A symmetric arch: the curve never goes back past its start or its end.
  for (const auto& point : json["curve"]) {
    EXPECT_GT(point[2].get<double>(), -1e-9);
  }
}

TEST(SolveCommand, ANonConvergedSolveIsNeverAdmissible) {
  const std::string plate = test::temp_file("steel_strip.json", kSteelStrip);
  const std::string solve = "solve --plate " + plate + " --grasp 0.3 0 0 --max-iterations 2";
  const auto json_run = test::run_fprm(solve + " --json");
  EXPECT_EQ(json_run.exit_code, 6) << json_run.err;
  EXPECT_NE(json_run.err.find("no stable equilibrium found"), std::string::npos) << json_run.err;
  const auto json = nlohmann::json::parse(json_run.out);
  EXPECT_FALSE(json["converged"].get<bool>());
  EXPECT_FALSE(json["admissible"].get<bool>());
  EXPECT_NE(json["reason"].get<std::string>().find("did not converge"), std::string::npos);
  const auto text_run = test::run_fprm(solve);
  EXPECT_EQ(text_run.exit_code, 6);
  EXPECT_NE(text_run.out.find("verdict      NOT admissible: no stable equilibrium found"),
            std::string::npos)
      << text_run.out;
}

struct BadInput {
  const char* name;
  std::string plate_json;  // empty: use the arguments as they are
  std::string arguments;
  std::string expected_in_message;
};

// Test names and logs show the case's name, not its bytes.
void PrintTo(const BadInput& bad, std::ostream* out) { *out << bad.name; }

class SolveBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(SolveBadInput, ExitsWithTwoAndNamesTheCulprit) {
  const BadInput& bad = GetParam();
  std::string arguments = bad.arguments;
  if (!bad.plate_json.empty())
    arguments = "--plate " + test::temp_file(std::string(bad.name) + ".json", bad.plate_json) +
                " " + arguments;
  const auto run = test::run_fprm("solve " + arguments);
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_NE(run.err.find(bad.expected_in_message), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << "one line: " << run.err;
}

const std::string kGood = R"("width": 0.06, "thickness": 0.0005, "material": "spring_steel")";

INSTANTIATE_TEST_SUITE_P(
    Cases, SolveBadInput,
    ::testing::Values(
        BadInput{"missing_file", "", "--plate /nonexistent.json --grasp 0.4 0 0", "nonexistent"},
        BadInput{"bad_json", "{\"length\": ", "--grasp 0.4 0 0", "not valid JSON"},
        BadInput{"missing_key", "{" + kGood + "}", "--grasp 0.4 0 0", "'length'"},
        BadInput{"nan", "{\"length\": \"NaN\", " + kGood + "}", "--grasp 0.4 0 0", "'length'"},
        BadInput{"negative_length", "{\"length\": -0.5, " + kGood + "}", "--grasp 0.4 0 0",
                 "'length' = -0.5"},
        BadInput{"poisson", R"({"length": 0.5, "width": 0.06, "thickness": 0.0005,
                 "youngs_modulus": 2e11, "poisson_ratio": 0.5, "yield_strain": 0.006})",
                 "--grasp 0.4 0 0", "'poisson_ratio' = 0.5"},
        BadInput{"thick", R"({"length": 0.5, "width": 0.06, "thickness": 0.6,
                 "material": "spring_steel"})",
                 "--grasp 0.4 0 0", "'thickness'"},
        BadInput{"few_points", "{\"length\": 0.5, \"control_points\": 4, " + kGood + "}",
                 "--grasp 0.4 0 0", "'control_points' = 4"},
        BadInput{"unknown_key", "{\"length\": 0.5, \"lenght\": 1, " + kGood + "}",
                 "--grasp 0.4 0 0", "'lenght'"},
        BadInput{"unknown_material", R"({"length": 0.5, "width": 0.06, "thickness": 0.0005,
                 "material": "unobtainium"})",
                 "--grasp 0.4 0 0", "unobtainium"},
        BadInput{"few_grasp_values", "{\"length\": 0.5, " + kGood + "}", "--grasp 0.4 0",
                 "--grasp"},
        BadInput{"flag_points", "{\"length\": 0.5, " + kGood + "}",
                 "--grasp 0.4 0 0 --control-points 3", "--control-points"},
        BadInput{"flag_iterations", "{\"length\": 0.5, " + kGood + "}",
                 "--grasp 0.4 0 0 --max-iterations -1", "--max-iterations"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace fprm
