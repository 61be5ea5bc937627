// A path of an elastica plate in its file: each waypoint's midline and start wrench under its
// own key, and the Bézier fit as its control points for readers that know only that model.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fprm/geometry/input_error.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/mechanics/elastica_model.hpp"
#include "fprm/mechanics/elastica_shape.hpp"

namespace fprm {
namespace {

using nlohmann::json;

Plate elastica_belt() {
  Plate plate{0.5, 0.06, 0.0005, *material_preset("spring_steel"), 16};
  plate.model = PlateModel::elastica;
  return plate;
}

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("fprm_elastica_path_" + name)).string();
}

// Two waypoints of a buckled and a tilted belt, their midlines of 129 vertices.
struct TwoWaypoints {
  PathFile path;
  std::vector<ElasticaSolution> solved;
};

TwoWaypoints two_waypoints() {
  TwoWaypoints out;
  out.path.plate = elastica_belt();
  const ElasticaSolver solver(out.path.plate, elastica_shape_options(out.path.plate, 128));
  for (const Grasp& grasp : {Grasp{0.4, 0.0, 0.0}, Grasp{0.4, 0.05, 0.5}}) {
    out.solved.push_back(solver.solve(grasp));
    Configuration waypoint;
    waypoint.grasp = grasp;
    waypoint.shape = elastica_shape(out.solved.back(), 128);
    out.path.waypoints.push_back(waypoint);
  }
  return out;
}

TEST(ElasticaPathFile, KeepsTheMidlinesAndFitsTheStartWrenches) {
  const TwoWaypoints given = two_waypoints();
  const std::string file = temp("round_trip.json");
  write_path_file(file, given.path);
  const json written = json::parse(std::ifstream(file));
  const PathFile read = read_path_file(file);
  ASSERT_EQ(read.waypoints.size(), 2u);
  ASSERT_EQ(read.starts.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(read.waypoints[i].shape, given.path.waypoints[i].shape);
    // The wrench shot from the midline is the equilibrium's own.
    const ElasticaSolution& e = given.solved[i];
    EXPECT_NEAR(read.starts[i].curvature, e.curvature[0], 1e-7 * std::abs(e.curvature[0]) + 1e-9);
    EXPECT_LT((read.starts[i].force - e.force).norm(), 1e-7 * e.force.norm() + 1e-9);
    // The Bézier fit: the plate's count, on the grasp's fixed points.
    const json& points = written["waypoints"][i]["control_points"];
    ASSERT_EQ(points.size(), 16u);
    EXPECT_NEAR(points[15][0].get<double>(), given.path.waypoints[i].grasp.x1, 1e-12);
    EXPECT_EQ(written["waypoints"][i]["elastica"]["midline"].size(), 129u);
  }
  std::filesystem::remove(file);
}

TEST(ElasticaPathFile, WritesTheStartWrenchesItIsGiven) {
  TwoWaypoints given = two_waypoints();
  given.path.starts = {{1.5, {2.0, -3.0}}, {0.25, {0.0, 4.0}}};
  const std::string file = temp("given.json");
  write_path_file(file, given.path);
  const PathFile read = read_path_file(file);
  ASSERT_EQ(read.starts.size(), 2u);
  EXPECT_EQ(read.starts[0].curvature, 1.5);
  EXPECT_EQ(read.starts[1].force, Eigen::Vector2d(0.0, 4.0));
  std::filesystem::remove(file);
}

// The key at fault of a file whose first waypoint is `broken` by a change.
std::string fault_of(const std::function<void(json&)>& broken) {
  const std::string file = temp("broken.json");
  write_path_file(file, two_waypoints().path);
  json document = json::parse(std::ifstream(file));
  broken(document["waypoints"][0]);
  std::ofstream(file) << document.dump();
  std::string field;
  try {
    read_path_file(file);
  } catch (const InputError& error) {
    field = error.field();
  }
  std::filesystem::remove(file);
  return field;
}

TEST(ElasticaPathFile, NamesTheKeyOfABadElasticaWaypoint) {
  EXPECT_EQ(fault_of([](json& w) { w.erase("elastica"); }), "waypoints[0].elastica");
  EXPECT_EQ(fault_of([](json& w) { w["elastica"]["force"] = {1.0}; }),
            "waypoints[0].elastica.force");
  EXPECT_EQ(fault_of([](json& w) { w["elastica"].erase("start_curvature"); }),
            "waypoints[0].elastica.start_curvature");
  EXPECT_EQ(fault_of([](json& w) {
              w["elastica"]["midline"] = {{0.0, 0.0, 0.0}, {0.4, 0.0, 0.0}};
            }),
            "waypoints[0].elastica.midline");
  EXPECT_EQ(fault_of([](json& w) {
              w["elastica"]["midline"][3] = {0.1, 0.2, 0.0};
            }),
            "waypoints[0].elastica.midline[3]");
  EXPECT_EQ(fault_of([](json& w) { w["elastica"]["torque"] = 1.0; }),
            "waypoints[0].elastica.torque");
}

}  // namespace
}  // namespace fprm
