#include "fprm/geometry/obstacle_assembly.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/mesh_reader.hpp"
#include "tests/geometry/test_meshes.hpp"
#include "tests/support/eigen_compare.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

const char* kCubeOff =
    "OFF\n8 6 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
    "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";

class ObstacleAssemblyFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fprm_geometry_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }

  // Expects InputError attributed to `path`, and returns its message.
  static std::string load_error(const std::string& path) {
    try {
      ObstacleAssembly::load({{path, {}}});
    } catch (const InputError& error) {
      EXPECT_EQ(error.source(), path);
      EXPECT_NE(std::string(error.what()).find(path), std::string::npos);
      return error.what();
    }
    ADD_FAILURE() << "no InputError for " << path;
    return {};
  }

  fs::path dir_;
};

TEST_F(ObstacleAssemblyFiles, LoadsAClosedCubeInEveryFormat) {
  const std::string ascii_ply =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement face 6\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n"
      "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
  std::string binary_ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\n"
      "property float y\nproperty float z\nelement face 12\n"
      "property list uchar int vertex_indices\nend_header\n";
  const TriangleMesh cube = test::box_mesh(Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones());
  for (int v = 0; v < 8; ++v)
    for (int k = 0; k < 3; ++k) {
      const auto value = static_cast<float>(cube.vertices(v, k));
      binary_ply.append(reinterpret_cast<const char*>(&value), sizeof value);
    }
  for (int f = 0; f < 12; ++f) {
    binary_ply.push_back(3);
    for (int k = 0; k < 3; ++k) {
      const std::int32_t index = cube.faces(f, k);
      binary_ply.append(reinterpret_cast<const char*>(&index), sizeof index);
    }
  }
  std::string obj, stl = "solid cube\n";
  for (int v = 0; v < 8; ++v)
    obj += "v " + std::to_string(cube.vertices(v, 0)) + " " + std::to_string(cube.vertices(v, 1)) +
           " " + std::to_string(cube.vertices(v, 2)) + "\n";
  for (int f = 0; f < 12; ++f) {
    obj += "f " + std::to_string(cube.faces(f, 0) + 1) + " " +
           std::to_string(cube.faces(f, 1) + 1) + " " + std::to_string(cube.faces(f, 2) + 1) + "\n";
    stl += "facet normal 0 0 0\nouter loop\n";
    for (int k = 0; k < 3; ++k)
      stl += "vertex " + std::to_string(cube.vertices(cube.faces(f, k), 0)) + " " +
             std::to_string(cube.vertices(cube.faces(f, k), 1)) + " " +
             std::to_string(cube.vertices(cube.faces(f, k), 2)) + "\n";
    stl += "endloop\nendfacet\n";
  }
  stl += "endsolid cube\n";
  std::string binary_stl(80, ' ');  // header, then facet count and 50-byte facets
  const std::uint32_t facets = 12;
  binary_stl.append(reinterpret_cast<const char*>(&facets), sizeof facets);
  for (int f = 0; f < 12; ++f) {
    float values[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k)
      for (int axis = 0; axis < 3; ++axis)
        values[3 + 3 * k + axis] = static_cast<float>(cube.vertices(cube.faces(f, k), axis));
    binary_stl.append(reinterpret_cast<const char*>(values), sizeof values);
    binary_stl.append(2, '\0');
  }
  for (const std::string& path :
       {write("cube.off", kCubeOff), write("cube.ply", ascii_ply),
        write("cube_bin.ply", binary_ply), write("cube.obj", obj), write("cube.stl", stl)}) {
    const ObstacleAssembly assembly = ObstacleAssembly::load({{path, {}}});
    EXPECT_EQ(assembly.triangle_count(), 12u) << path;
    EXPECT_EQ(assembly.mesh().vertices.rows(), 8) << path;  // STL's repeated vertices merged
    EXPECT_TRUE(assembly.warnings().empty()) << path << ": " << assembly.warnings().front();
    ASSERT_EQ(assembly.parts().size(), 1u);
    EXPECT_TRUE(assembly.parts()[0].closed()) << path;
    EXPECT_NEAR(std::abs(enclosed_volume(assembly.mesh())), 1.0, 1e-12) << path;
  }
}

TEST_F(ObstacleAssemblyFiles, PlacesPartsByTheirPoses) {
  const std::string path = write("cube.off", kCubeOff);
  Pose pose;
  pose.translation = Eigen::Vector3d(0, 0, 2);
  pose.rotation = Eigen::Vector3d(0, 0, std::numbers::pi / 2);  // x -> y
  const ObstacleAssembly assembly = ObstacleAssembly::load({{path, {}}, {path, pose}});
  EXPECT_EQ(assembly.triangle_count(), 24u);
  EXPECT_EQ(assembly.component_closed().size(), 2u);
  EXPECT_TRUE(test::near(assembly.parts()[1].bounds.min(), Eigen::Vector3d(-1, 0, 2), 1e-15));
  EXPECT_TRUE(test::near(assembly.bounds().max(), Eigen::Vector3d(1, 1, 3), 1e-15));
}

TEST_F(ObstacleAssemblyFiles, TriangulatesNonConvexPolygons) {
  // An L-shaped hexagon of area 3: the fan from vertex 0 would be wrong, CGAL's is not.
  const std::string path =
      write("l.off", "OFF\n6 1 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n6 3 4 5 0 1 2\n");
  const ObstacleAssembly assembly = ObstacleAssembly::load({{path, {}}});
  ASSERT_EQ(assembly.triangle_count(), 4u);
  double area = 0.0;
  const TriangleMesh& m = assembly.mesh();
  for (int f = 0; f < 4; ++f) {
    const Eigen::Vector3d a = m.vertices.row(m.faces(f, 0)), b = m.vertices.row(m.faces(f, 1)),
                          c = m.vertices.row(m.faces(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  EXPECT_NEAR(area, 3.0, 1e-12);
}

TEST_F(ObstacleAssemblyFiles, WarnsAboutOpenNonManifoldAndSelfIntersectingMeshes) {
  const ObstacleAssembly open = ObstacleAssembly::load(
      {{write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"), {}}});
  ASSERT_EQ(open.warnings().size(), 1u);
  EXPECT_NE(open.warnings()[0].find("quad.off: open mesh: 4 boundary edges"), std::string::npos)
      << open.warnings()[0];
  EXPECT_FALSE(open.parts()[0].closed());

  const ObstacleAssembly fin = ObstacleAssembly::load(
      {{write("fin.off",
              "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 1 4\n"),
        {}}});
  EXPECT_EQ(fin.parts()[0].non_manifold_edges, 1);
  bool named = false;
  for (const std::string& w : fin.warnings()) named |= w.find("non-manifold") != std::string::npos;
  EXPECT_TRUE(named);

  const ObstacleAssembly crossing = ObstacleAssembly::load(
      {{write("x.off",
              "OFF\n6 2 0\n0 0 0\n2 0 0\n0 2 0\n0.5 0.5 -1\n0.5 0.5 1\n3 3 0\n3 0 1 2\n3 3 4 5\n"),
        {}}});
  EXPECT_EQ(crossing.parts()[0].self_intersections, 1);
  named = false;
  for (const std::string& w : crossing.warnings())
    named |= w.find("x.off: self-intersecting mesh: 1 pairs") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST_F(ObstacleAssemblyFiles, RejectsBadFilesNamingThem) {
  EXPECT_NE(load_error(write("empty.off", "OFF\n0 0 0\n")).find("empty"), std::string::npos);
  EXPECT_NE(load_error(write("flat.off", "OFF\n3 1 0\n0 0 0\n1 1 1\n2 2 2\n3 0 1 2\n"))
                .find("degenerate"),
            std::string::npos);
  EXPECT_NE(load_error(write("repeat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"))
                .find("degenerate"),
            std::string::npos);
  load_error(write("range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"));
  load_error(write("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n0 1 0\n3 0 1 2\n"));
  load_error(write("garbage.off", "this is not a mesh\n"));
  EXPECT_NE(load_error(write("cube.step", "ISO-10303-21;")).find("unsupported"), std::string::npos);
  EXPECT_NE(load_error((dir_ / "missing.off").string()).find("no such file"), std::string::npos);
  EXPECT_NE(load_error(write("faces.off", "OFF\n3 300000000 0\n0 0 0\n1 0 0\n0 1 0\n"))
                .find("face count"),
            std::string::npos);
}

TEST(ObstacleAssembly, ValidatesInMemoryMeshes) {
  auto error_of = [](const TriangleMesh& mesh) -> std::string {
    try {
      ObstacleAssembly::from_meshes({{"part", mesh, {}}});
    } catch (const InputError& error) {
      EXPECT_EQ(error.source(), "part");
      return error.reason();
    }
    ADD_FAILURE() << "accepted";
    return {};
  };
  TriangleMesh good = test::plane_mesh(1.0, 0.0);
  TriangleMesh nan = good;
  nan.vertices(2, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(nan).find("finite"), std::string::npos);
  TriangleMesh inf = good;
  inf.vertices(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_NE(error_of(inf).find("finite"), std::string::npos);
  TriangleMesh range = good;
  range.faces(1, 2) = 4;
  EXPECT_NE(error_of(range).find("out of range"), std::string::npos);
  TriangleMesh negative = good;
  negative.faces(0, 0) = -1;
  EXPECT_NE(error_of(negative).find("out of range"), std::string::npos);
  TriangleMesh sliver = good;
  sliver.vertices.row(2) = 0.5 * (sliver.vertices.row(0) + sliver.vertices.row(1));
  EXPECT_NE(error_of(sliver).find("degenerate"), std::string::npos);
  EXPECT_NE(error_of(TriangleMesh{}).find("empty"), std::string::npos);
  EXPECT_EQ(ObstacleAssembly::from_meshes({}).triangle_count(), 0u);
}

}  // namespace
}  // namespace fprm
