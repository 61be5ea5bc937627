// The fprm-roadmap file: a roadmap from a real plan reads back bit for bit and answers the same
// query again with almost no work; roadmaps built for another plate, scene or resolution, and
// damaged files, are refused with an InputError naming the file and the field.

#include "fprm/io/roadmap_file.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "fprm/geometry/collision_world.hpp"
#include "fprm/geometry/input_error.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/planning/collision_validator.hpp"
#include "fprm/planning/equilibrium_shape_solver.hpp"
#include "tests/support/sanitizer_scale.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("fprm_roadmap_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i)
    if (!same_bits(a.data()[i], b.data()[i])) return false;
  return true;
}

bool same_bits(const Configuration& a, const Configuration& b) {
  return same_bits(a.grasp.x1, b.grasp.x1) && same_bits(a.grasp.x3, b.grasp.x3) &&
         same_bits(a.grasp.theta, b.grasp.theta) &&
         same_bits(a.pose.translation, b.pose.translation) &&
         same_bits(a.pose.rotation, b.pose.rotation) && same_bits(a.shape, b.shape);
}

/// The bundled open scene (tests/data/open_scene) ready for planning, as `fprm plan` builds it,
/// with the goal moved behind the cube (0.25 m sideways): the straight motion hits the cube, so
/// the first plan needs a basic step (a few seconds).
struct OpenScene {
  Scene scene = read_scene(std::string(FPRM_TEST_DATA_DIR) + "/open_scene/scene.json");
  PlannerSettings settings =
      parse_planner_settings(scene.planner, scene.path, scene.plate, scene.workspace);
  CollisionWorld world{ObstacleAssembly::load(scene.obstacles)};
  CollisionValidator validator{scene.plate, world,
                               ValidityRules{scene.workspace, scene.clearance, {}}};
  EquilibriumShapeSolver solver{scene.plate};
  Configuration start{scene.start.grasp, scene.start.pose, {}};
  Configuration goal{
      scene.goal.grasp, Pose{Eigen::Vector3d(0.0, 0.25, 0.0), scene.goal.pose.rotation}, {}};
};

/// A tiny hand-made roadmap in the open scene's context, for the refusal tests.
Roadmap tiny_roadmap(const Plate& plate) {
  Roadmap roadmap{ConfigurationMetric(plate.length)};
  for (int i = 0; i < 3; ++i) {
    Configuration c;
    c.grasp = Grasp{plate.length - 0.01 * i, 0.0, 0.0};
    c.pose.translation << 0.1 * i, -0.0, 1.0 / 3.0;
    c.shape = ControlPoints::Zero(2, plate.control_points);
    c.shape.row(0).setLinSpaced(0.0, c.grasp.x1);
    roadmap.add_node(std::move(c));
  }
  roadmap.add_edge(0, 1);
  roadmap.record_attempt(0, 1, true);
  roadmap.record_attempt(1, 2, false);
  return roadmap;
}

/// The InputError that reading `file` against `context` throws (fails the test if none).
InputError refusal(const std::string& file, const RoadmapContext& context) {
  try {
    read_roadmap_file(file, context);
  } catch (const InputError& error) {
    return error;
  }
  ADD_FAILURE() << file << " was accepted";
  return InputError("", "", "", "");
}

class RoadmapFileTest : public ::testing::Test {
 protected:
  OpenScene open;
  RoadmapContext context = roadmap_context(open.scene, open.settings.options, SolveOptions{});
  std::string file = temp_path("tiny.json");
  void SetUp() override {
    write_roadmap_file(file, context, tiny_roadmap(open.scene.plate), {12, 34});
  }
  void TearDown() override { fs::remove(file); }
};

TEST_F(RoadmapFileTest, ARealPlanRoundTripsBitForBitAndAnswersTheQueryAgainCheaply) {
  FlexiblePrm planner(open.scene.plate, open.solver, open.validator, open.settings.options);
  planner.set_query(open.start, open.goal);
  ASSERT_EQ(planner.solve(TerminationCondition::after_seconds(test::time_budget(60))),
            PlannerStatus::solved);
  const std::uint64_t first_equilibria = planner.stats().equilibria;
  const Roadmap& built = planner.roadmap();
  ASSERT_GT(built.edge_count(), 0u);
  write_roadmap_file(file, context, built, planner.stream_positions());

  RoadmapFile read = read_roadmap_file(file, context);
  EXPECT_EQ(read.streams.grasp_samples, planner.stream_positions().grasp_samples);
  EXPECT_EQ(read.streams.walks, planner.stream_positions().walks);
  ASSERT_EQ(read.roadmap.node_count(), built.node_count());
  for (std::size_t i = 0; i < built.node_count(); ++i) {
    EXPECT_TRUE(same_bits(read.roadmap.node(i).configuration, built.node(i).configuration)) << i;
    EXPECT_EQ(read.roadmap.node(i).attempts, built.node(i).attempts) << i;
    EXPECT_EQ(read.roadmap.node(i).failures, built.node(i).failures) << i;
  }
  ASSERT_EQ(read.roadmap.edge_count(), built.edge_count());
  for (std::size_t e = 0; e < built.edge_count(); ++e) {
    EXPECT_EQ(read.roadmap.edges()[e].from, built.edges()[e].from);
    EXPECT_EQ(read.roadmap.edges()[e].to, built.edges()[e].to);
    EXPECT_TRUE(same_bits(read.roadmap.edges()[e].length, built.edges()[e].length));
  }
  EXPECT_EQ(read.roadmap.component_count(), built.component_count());
  // Bit-exact shapes replay every saved edge: the local planner accepts each one again.
  for (const RoadmapEdge& edge : read.roadmap.edges())
    EXPECT_EQ(planner.local_planner()
                  .plan(read.roadmap.node(edge.from).configuration,
                        read.roadmap.node(edge.to).configuration)
                  .outcome,
              LocalPlanOutcome::success);
  // Writing what was read gives the same bytes.
  const std::string again = temp_path("again.json");
  write_roadmap_file(again, read.context, read.roadmap, read.streams);
  EXPECT_EQ(slurp(again), slurp(file));
  fs::remove(again);

  FlexiblePrm restored(open.scene.plate, open.solver, open.validator, open.settings.options);
  restored.restore(std::move(read.roadmap), read.streams);
  restored.set_query(open.start, open.goal);
  ASSERT_EQ(restored.solve(TerminationCondition::after_seconds(test::time_budget(60))),
            PlannerStatus::solved);
  EXPECT_EQ(restored.stats().basic_steps, 0u);
  EXPECT_LT(restored.stats().equilibria, first_equilibria);
}

TEST_F(RoadmapFileTest, TheTinyRoadmapReadsBackWithItsCountersAndStreams) {
  const RoadmapFile read = read_roadmap_file(file, context);
  EXPECT_EQ(read.streams.grasp_samples, 12u);
  EXPECT_EQ(read.streams.walks, 34u);
  ASSERT_EQ(read.roadmap.node_count(), 3u);
  EXPECT_EQ(read.roadmap.node(1).attempts, 2u);
  EXPECT_EQ(read.roadmap.node(1).failures, 1u);
  EXPECT_EQ(read.roadmap.component_count(), 2u);
  // -0.0 and 1/3 keep their bits.
  EXPECT_TRUE(same_bits(read.roadmap.node(2).configuration,
                        tiny_roadmap(open.scene.plate).node(2).configuration));
}

TEST_F(RoadmapFileTest, AnotherPlateSceneOrResolutionIsRefusedNamingTheField) {
  RoadmapContext other = context;
  other.plate.length += 1e-9;
  InputError error = refusal(file, other);
  EXPECT_EQ(error.source(), file);
  EXPECT_EQ(error.field(), "plate.length");
  EXPECT_EQ(error.value(), "0.5");

  other = context;
  other.plate.control_points += 1;
  EXPECT_EQ(refusal(file, other).field(), "plate.control_points");

  other = context;
  other.resolution *= 2;
  error = refusal(file, other);
  EXPECT_EQ(error.field(), "built_for.resolution");
  EXPECT_NE(std::string(error.what()).find(file), std::string::npos) << error.what();

  // The same mesh moved by 1 mm is another scene.
  Scene moved = open.scene;
  moved.obstacles.front().pose.translation.z() += 1e-3;
  EXPECT_EQ(refusal(file, roadmap_context(moved, open.settings.options, SolveOptions{})).field(),
            "built_for.obstacles");

  other = context;
  other.clearance = 1e-3;
  EXPECT_EQ(refusal(file, other).field(), "built_for.clearance");
  other = context;
  other.workspace.max().x() = 2.0;
  EXPECT_EQ(refusal(file, other).field(), "built_for.workspace");
  other = context;
  other.rigid = true;
  EXPECT_EQ(refusal(file, other).field(), "built_for.rigid");
  // Shapes solved with another energy quadrature (e.g. the paper's Simpson rule, or the
  // composite Gauss rule of earlier fprm versions) are other equilibria.
  SolveOptions simpson;
  simpson.quadrature = Quadrature::simpson;
  error = refusal(file, roadmap_context(open.scene, open.settings.options, simpson));
  EXPECT_EQ(error.field(), "built_for.quadrature");
  EXPECT_EQ(error.value(), "\"gauss-legendre 48\"");
}

TEST_F(RoadmapFileTest, TruncatedGarbageAndInconsistentFilesAreInputErrors) {
  const std::string text = slurp(file);
  for (const std::size_t keep : {std::size_t{0}, text.size() / 3, text.size() - 4}) {
    std::ofstream(file, std::ios::trunc) << text.substr(0, keep);
    EXPECT_EQ(refusal(file, context).source(), file) << keep;
  }
  std::ofstream(file, std::ios::trunc) << "\x89PNG garbage \x01\x02";
  EXPECT_EQ(refusal(file, context).source(), file);

  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    const std::size_t at = changed.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    changed.replace(at, from.size(), to);
    std::ofstream(file, std::ios::trunc) << changed;
    return refusal(file, context);
  };
  EXPECT_EQ(edited("\"edges\":[\n[0,1]", "\"edges\":[\n[0,3]").field(), "edges[0]");
  EXPECT_EQ(edited("\"edges\":[\n[0,1]", "\"edges\":[\n[1,1]").field(), "edges[0]");
  EXPECT_EQ(edited("\"failures\":0", "\"failures\":9").field(), "nodes[0].failures");
  EXPECT_EQ(edited("fprm-roadmap", "fprm-path").field(), "format");
  EXPECT_EQ(edited("\"version\":1", "\"version\":2").field(), "version");
  EXPECT_EQ(edited("\"walks\":34", "\"walks\":-34").field(), "streams.walks");
  EXPECT_EQ(edited("\"edges\":[\n[0,1]", "\"edges\":[\n7").field(), "edges");
  EXPECT_EQ(edited("\"edges\":[\n[0,1]", "\"edges\":[\n[0,\"1\"]").field(), "edges[0]");
  EXPECT_EQ(edited("\"nodes\":[\n", "\"nodes\":[\n[],").field(), "nodes");
  EXPECT_EQ(edited("\"nodes\":[\n{\"attempts\"", "\"nodes\":[\n{\"attempt\"").field(),
            "nodes[0].attempt");
  // One control point short: named as the node's, not mistaken for another plate.
  EXPECT_EQ(edited("[0.0,0.0,0.0],", "").field(), "nodes[0].control_points");
  EXPECT_THROW(read_roadmap_file(temp_path("missing.json"), context), InputError);
}

TEST_F(RoadmapFileTest, WritingLeavesNoTemporaryFileBehind) {
  write_roadmap_file(file, context, tiny_roadmap(open.scene.plate), {1, 2});
  for (const auto& entry : fs::directory_iterator(fs::path(file).parent_path()))
    EXPECT_EQ(entry.path().filename().string().find(fs::path(file).filename().string() + ".tmp"),
              std::string::npos)
        << entry.path();
  EXPECT_EQ(read_roadmap_file(file, context).streams.walks, 2u);
}

// An elastica plate's roadmap: its nodes' midlines and the planner's start wrenches read back bit
// for bit (an unknown one as none); the shapes' vertex count and the shooting's steps are what it
// was built for, so a Bézier roadmap is refused for it, and a Bézier roadmap takes no wrenches.
TEST_F(RoadmapFileTest, AnElasticaRoadmapKeepsItsMidlinesAndStartWrenches) {
  Scene elastica_scene = open.scene;
  elastica_scene.plate.model = PlateModel::elastica;
  const RoadmapContext elastica =
      roadmap_context(elastica_scene, open.settings.options, SolveOptions{});
  EXPECT_EQ(elastica.shape_points, 129);
  EXPECT_EQ(elastica.quadrature, "elastica, 128 RK4 steps, 129 vertices");
  Roadmap roadmap{ConfigurationMetric(elastica_scene.plate.length)};
  for (int i = 0; i < 2; ++i) {
    Configuration c;
    c.grasp = Grasp{0.4 + 0.01 * i, 0.0, 0.0};
    c.shape = ControlPoints::Zero(2, 129);
    c.shape.row(0).setLinSpaced(0.0, c.grasp.x1);
    c.shape(1, 64) = 0.1 / 3.0;
    roadmap.add_node(std::move(c));
  }
  const std::vector<StartWrench> starts = {{1.0 / 3.0, {-21.5, 0.1}},
                                           {std::numeric_limits<double>::quiet_NaN(), {0.0, 0.0}}};
  const std::string file = temp_path("elastica.json");
  write_roadmap_file(file, elastica, roadmap, {3, 4}, starts);
  const RoadmapFile read = read_roadmap_file(file, elastica);
  ASSERT_EQ(read.starts.size(), 2u);
  EXPECT_TRUE(same_bits(read.starts[0].curvature, 1.0 / 3.0));
  EXPECT_EQ(read.starts[0].force, Eigen::Vector2d(-21.5, 0.1));
  EXPECT_TRUE(std::isnan(read.starts[1].curvature));
  EXPECT_TRUE(same_bits(read.roadmap.node(0).configuration, roadmap.node(0).configuration));

  const std::string bezier = temp_path("bezier_for_elastica.json");
  write_roadmap_file(bezier, context, tiny_roadmap(open.scene.plate), {1, 2});
  EXPECT_EQ(refusal(bezier, elastica).field(), "built_for.quadrature");
  std::string text = slurp(bezier);
  text.replace(text.find("\"attempts\""), 0, "\"elastica_start\":[1,2,3],");
  std::ofstream(bezier) << text;
  EXPECT_EQ(refusal(bezier, context).field(), "nodes[0].elastica_start");
  fs::remove(file);
  fs::remove(bezier);
}

}  // namespace
}  // namespace fprm
