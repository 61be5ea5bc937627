#include "fprm/io/planner_settings.hpp"

#include <gtest/gtest.h>

#include "fprm/geometry/input_error.hpp"
#include "tests/support/test_plates.hpp"

namespace fprm {
namespace {

const Eigen::AlignedBox3d kWorkspace(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));

TEST(PlannerSettings, DefaultsAndCountsAreRead) {
  const PlannerSettings defaults = parse_planner_settings(nlohmann::json::object(), "s.json",
                                                          test::spring_steel_belt(), kWorkspace);
  EXPECT_EQ(defaults.options.slide_origins, 4u);
  EXPECT_EQ(defaults.options.enhancement_nodes, 100u);
  const PlannerSettings paper =
      parse_planner_settings({{"slide_origins", 0}, {"enhancement_nodes", 50}}, "s.json",
                             test::spring_steel_belt(), kWorkspace);
  EXPECT_EQ(paper.options.slide_origins, 0u);
  EXPECT_EQ(paper.options.enhancement_nodes, 50u);
}

TEST(PlannerSettings, TreeShareIsAFractionBelowOne) {
  const Plate belt = test::spring_steel_belt();
  EXPECT_EQ(parse_planner_settings(nlohmann::json::object(), "s.json", belt, kWorkspace)
                .options.tree_share,
            0.5);
  EXPECT_EQ(
      parse_planner_settings({{"tree_share", 0}}, "s.json", belt, kWorkspace).options.tree_share,
      0.0);
  for (const nlohmann::json& bad : {nlohmann::json(-0.1), nlohmann::json(1.0),
                                    nlohmann::json("half"), nlohmann::json(nullptr)}) {
    try {
      parse_planner_settings({{"tree_share", bad}}, "s.json", belt, kWorkspace);
      ADD_FAILURE() << bad.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("tree_share"), std::string::npos) << e.what();
    }
  }
}

TEST(PlannerSettings, BadCountsAndUnknownKeysNameTheField) {
  for (const nlohmann::json& bad :
       {nlohmann::json{{"slide_origins", -1}}, nlohmann::json{{"slide_origins", 1.5}},
        nlohmann::json{{"slides", 2}}}) {
    try {
      parse_planner_settings(bad, "s.json", test::spring_steel_belt(), kWorkspace);
      ADD_FAILURE() << bad.dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("slide"), std::string::npos) << e.what();
    }
  }
}

TEST(PlannerSettings, StrategyIsFprmOrPaper) {
  const Plate belt = test::spring_steel_belt();
  EXPECT_EQ(
      parse_planner_settings(nlohmann::json::object(), "s.json", belt, kWorkspace).options.strategy,
      PlannerStrategy::fprm);
  EXPECT_EQ(
      parse_planner_settings({{"strategy", "paper"}}, "s.json", belt, kWorkspace).options.strategy,
      PlannerStrategy::paper);
  EXPECT_EQ(
      parse_planner_settings({{"strategy", "fprm"}}, "s.json", belt, kWorkspace).options.strategy,
      PlannerStrategy::fprm);
  EXPECT_EQ(
      parse_planner_settings({{"strategy", "trees"}}, "s.json", belt, kWorkspace).options.strategy,
      PlannerStrategy::trees);
  for (const nlohmann::json& bad :
       {nlohmann::json{{"strategy", "Paper"}}, nlohmann::json{{"strategy", 1}}}) {
    try {
      parse_planner_settings(bad, "s.json", belt, kWorkspace);
      ADD_FAILURE() << bad.dump();
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("planner.strategy"), std::string::npos) << what;
      EXPECT_NE(what.find(bad["strategy"].dump()), std::string::npos) << what;
    }
  }
}

TEST(PlannerSettings, TreeStepsAreWrenchOrStraight) {
  const Plate belt = test::spring_steel_belt();
  const auto steps = [&](const nlohmann::json& planner) {
    return parse_planner_settings(planner, "s.json", belt, kWorkspace).options.tree_steps;
  };
  EXPECT_EQ(steps(nlohmann::json::object()), TreeSteps::wrench);
  EXPECT_EQ(steps({{"tree_steps", "wrench"}}), TreeSteps::wrench);
  EXPECT_EQ(steps({{"tree_steps", "straight"}}), TreeSteps::straight);
  try {
    steps({{"tree_steps", "curved"}});
    ADD_FAILURE() << "accepted \"curved\"";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner.tree_steps"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"wrench\" or \"straight\""), std::string::npos)
        << e.what();
  }
}

TEST(PlannerSettings, SamplerIsGraspOrWrench) {
  const Plate belt = test::spring_steel_belt();
  const auto sampler = [&](const nlohmann::json& planner) {
    return parse_planner_settings(planner, "s.json", belt, kWorkspace).options.sampler;
  };
  EXPECT_EQ(sampler(nlohmann::json::object()), GraspSampling::grasp);
  EXPECT_EQ(sampler({{"sampler", "grasp"}}), GraspSampling::grasp);
  EXPECT_EQ(sampler({{"sampler", "wrench"}}), GraspSampling::wrench);
  try {
    sampler({{"sampler", "Wrench"}});
    ADD_FAILURE() << "accepted \"Wrench\"";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("planner.sampler"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("\"grasp\" or \"wrench\""), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fprm
