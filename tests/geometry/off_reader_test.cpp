// OFF meshes as CAD tools, CGAL and Geomview write them: every keyword prefix, counts on the
// keyword's line or their own, comments, blank lines, CRLF, colours and normals after the values,
// polygons of any size; each malformed file refused by name. The bundled meshes read the same
// points and polygons as through CGAL's reader.

#include "fprm/geometry/off_reader.hpp"

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/geometry/temp_mesh_file.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

PolygonSoup read_text(const std::string& name, const std::string& text) {
  const std::string file = test::write_temp_mesh(name, text);
  const std::uintmax_t size = fs::file_size(file);
  PolygonSoup soup;
  try {
    soup = read_off(file, size);
  } catch (...) {
    fs::remove(file);
    throw;
  }
  fs::remove(file);
  return soup;
}

std::string refusal(const std::string& text) {
  return test::refusal("m.off", text,
                       [](const std::string& file) { read_off(file, fs::file_size(file)); });
}

using Polygons = std::vector<std::vector<std::size_t>>;

const Polygons kTetrahedronFaces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

void expect_tetrahedron(const PolygonSoup& soup, double scale = 1.0) {
  ASSERT_EQ(soup.points.size(), 4u);
  const double expected[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int v = 0; v < 4; ++v)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(soup.points[v][k], scale * expected[v][k]) << v;
  EXPECT_EQ(soup.polygons, kTetrahedronFaces);
}

TEST(OffReader, ReadsPlainOff) {
  expect_tetrahedron(read_text("plain.off",
                               "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                               "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
}

TEST(OffReader, ReadsCountsOnTheKeywordLineAndWithoutTheEdgeCount) {
  const std::string body = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3";
  expect_tetrahedron(read_text("keyword_line.off", "OFF 4 4 6\n" + body));
  expect_tetrahedron(read_text("no_edges.off", "OFF\n4 4\n" + body));
  // The face count's line is longer than the vertex count's, so that a vertex count kept from a
  // line read over would be freed memory.
  expect_tetrahedron(read_text("split.off", "OFF\n4 # vertices, then faces and edges\n4 0 # " +
                                                std::string(200, '-') + "\n" + body));
}

TEST(OffReader, SkipsColoursNormalsAndTextureCoordinates) {
  expect_tetrahedron(
      read_text("colours.off",
                "COFF\n4 4 6\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                "0 1 0 0 0 255 255\n0 0 1 0.5 0.5 0.5 1\n"
                "3 0 2 1 255 0 0\n3 0 1 3 0 255 0\n3 0 3 2 1\n3 1 2 3 0.1 0.2 0.3 1\n"));
  expect_tetrahedron(read_text("normals.off",
                               "NOFF\n4 4 0\n0 0 0 -1 -1 -1\n1 0 0 1 0 0\n0 1 0 0 1 0\n"
                               "0 0 1 0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
  expect_tetrahedron(read_text("everything.off",
                               "STCNOFF\n4 4 0\n0 0 0 0 0 -1 1 0 0 1 0.5 0.5\n"
                               "1 0 0 1 0 0 1 0 0 1 1 0\n0 1 0 0 1 0 1 0 0 1 0 1\n"
                               "0 0 1 0 0 1 1 0 0 1 1 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
}

TEST(OffReader, ReadsThreeDimensionalNOffAndHomogeneousOff) {
  expect_tetrahedron(read_text("dimension.off",
                               "nOFF\n3\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                               "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
  // w = 0.5 doubles every coordinate.
  expect_tetrahedron(read_text("homogeneous.off",
                               "4OFF\n4 4 6\n0 0 0 0.5\n1 0 0 0.5\n0 1 0 0.5\n0 0 1 0.5\n"
                               "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"),
                     2.0);
  expect_tetrahedron(read_text("both.off",
                               "4nOFF 3 4 4 6\n0 0 0 1\n2 0 0 2\n0 -1 0 -1\n0 0 4 4\n"
                               "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"));
}

TEST(OffReader, ReadsCommentsBlankLinesCrlfAndSignedNumbers) {
  expect_tetrahedron(read_text("comments.off",
                               "# written by a CAD tool\r\n\r\nOFF # the keyword\r\n# counts:\r\n"
                               "4 4 6 # V F E\r\n\r\n0 0 0\r\n+1e0\t0 0 # x = 1\r\n"
                               "  0 1.0 -0\r\n# between vertices\r\n0 0 +0.1e1\r\n\r\n"
                               "3 0 2 1 # a face\r\n3 0 1 3\r\n\t3 0 3 2\r\n3 1 2 3\r\n"
                               "# the end\r\n\r\n"));
}

TEST(OffReader, KeepsPolygonsOfMoreThanThreeVertices) {
  const PolygonSoup soup = read_text("polygons.off",
                                     "OFF\n6 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n2 1 0\n"
                                     "4 0 1 2 3\n5 1 4 5 2 3 255 0 0\n");
  ASSERT_EQ(soup.points.size(), 6u);
  EXPECT_EQ(soup.polygons, (Polygons{{0, 1, 2, 3}, {1, 4, 5, 2, 3}}));
}

struct Refused {
  const char* name;
  std::string text;
  std::vector<std::string> needles;
};

class OffRefusal : public ::testing::TestWithParam<Refused> {};

TEST_P(OffRefusal, NamesTheFieldAndTheValue) {
  const std::string message = refusal(GetParam().text);
  ASSERT_FALSE(message.empty()) << "read without an error";
  EXPECT_NE(message.find("m.off"), std::string::npos) << message;
  for (const std::string& needle : GetParam().needles)
    EXPECT_NE(message.find(needle), std::string::npos) << "'" << needle << "' in: " << message;
}

const std::string kTriangle = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n";
// Bytes enough for the declared elements, so that the body's own errors show.
const std::string kPadding = "# " + std::string(64, '.') + "\n";

INSTANTIATE_TEST_SUITE_P(
    Cases, OffRefusal,
    ::testing::Values(
        Refused{"Empty", "", {"'header'", "missing"}},
        Refused{"OnlyComments", "# nothing\n\n", {"'header'", "missing"}},
        Refused{"UnknownKeyword", "OFX\n3 1 0\n", {"'header'", "OFX"}},
        Refused{"PrefixOutOfOrder", "NCOFF\n3 1 0\n", {"'header'", "NCOFF"}},
        Refused{"Skeleton", "SKEL\n3 0\n0 0 0\n1 0 0\n0 1 0\n", {"'header'", "SKEL"}},
        Refused{"Binary", "OFF BINARY\n\x7f\xff\xff\xff", {"'format'", "binary OFF"}},
        Refused{"BinaryOnTheNextLine", "COFF\nBINARY\n", {"'format'", "COFF BINARY"}},
        Refused{"NoCounts", "OFF\n# none\n", {"'vertex count'", "missing"}},
        Refused{"NoFaceCount", "OFF 3", {"'face count'", "missing"}},
        Refused{"CountNotANumber", "OFF\nthree 1 0\n", {"'vertex count'", "three"}},
        Refused{"NegativeFaceCount", "OFF\n3 -1 0\n", {"'face count'", "-1"}},
        Refused{"FractionalCount", "OFF\n3 1.0 0\n", {"'face count'", "1.0"}},
        Refused{"EdgeCountNotANumber", "OFF\n3 1 x\n", {"'edge count'", "x"}},
        Refused{"MoreThanTheCounts", "OFF\n3 1 0 7\n", {"'header'", "3 1 0 7"}},
        Refused{"FourDimensions", "nOFF\n4\n3 1 0\n", {"'dimension'", "4", "3-dimensional"}},
        Refused{"TooManyVertices", "OFF\n1000000000 1 0\n0 0 0\n", {"'vertex count'", "bytes"}},
        Refused{"TooManyFaces",
                "OFF\n3 5 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
                {"'face count'", "5", "bytes"}},
        Refused{"VertexNotANumber",
                "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n",
                {"'vertex 1'", "zero", "not a number"}},
        Refused{"VertexTwoNumbersJoined",
                "OFF\n3 1 0\n0 0 0\n1-0 0\n0 1 0\n3 0 1 2\n",
                {"'vertex 1'", "1-0"}},
        Refused{"VertexBeyondADouble",
                "OFF\n3 1 0\n0 0 0\n1e400 0 0\n0 1 0\n3 0 1 2\n",
                {"'vertex 1'", "1e400", "range"}},
        Refused{"VertexOfTwoNumbers",
                "OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n" + kPadding,
                {"'vertex 1'", "x, y and z"}},
        Refused{"HomogeneousWithoutW",
                "4OFF\n3 1 0\n0 0 0 1\n1 0 0\n0 1 0 1\n3 0 1 2\n",
                {"'vertex 1'", "w"}},
        Refused{"HomogeneousWZero",
                "4OFF\n3 1 0\n0 0 0 1\n1 0 0 0\n0 1 0 1\n3 0 1 2\n",
                {"'vertex 1'", "= 0", "other than 0"}},
        Refused{"HomogeneousWInfinite",
                "4OFF\n3 1 0\n0 0 0 1\n1 0 0 inf\n0 1 0 1\n3 0 1 2\n",
                {"'vertex 1'", "inf"}},
        Refused{
            "EndsBeforeAVertex", "OFF\n3 1 0\n0 0 0\n1 0 0\n" + kPadding, {"'vertex 2'", "ends"}},
        Refused{"EndsBeforeAFace",
                "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + kPadding,
                {"'face 1'", "ends"}},
        Refused{"IndicesJoinedByAMinus",
                kTriangle + "3 0-5 4\n",
                {"'face 0'", "0-5", "not a vertex index"}},
        Refused{"NegativeIndex", kTriangle + "3 0 -5 4\n", {"'face 0'", "-5", "negative"}},
        Refused{"IndexOutOfRange", kTriangle + "3 0 1 3\n", {"'face 0'", "= 3", "out of range"}},
        Refused{"FractionalIndex", kTriangle + "3 0 1.0 2\n", {"'face 0'", "1.0"}},
        Refused{"FaceOfTwoVertices", kTriangle + "2 0 1\n", {"'face 0'", "2 vertices"}},
        Refused{"NegativeFaceSize", kTriangle + "-3 0 1 2\n", {"'face 0'", "-3", "vertex count"}},
        Refused{"FractionalFaceSize", kTriangle + "3.5 0 1 2\n", {"'face 0'", "3.5"}},
        Refused{"FaceShorterThanItsCount",
                kTriangle + "4 0 1 2\n" + kPadding,
                {"'face 0'", "fewer vertex indices", "4"}},
        Refused{"FaceWrappedOntoTheNextLine",
                kTriangle + "3 0 1\n2\n",
                {"'face 0'", "fewer vertex indices"}},
        Refused{"MoreFacesThanDeclared",
                kTriangle + "3 0 1 2\n3 0 2 1\n",
                {"'face count'", "3 0 2 1"}}),
    [](const ::testing::TestParamInfo<Refused>& info) { return std::string(info.param.name); });

/// The bundled OFF meshes and seeds, read by CGAL as the oracle.
std::vector<fs::path> bundled_off_files() {
  std::vector<fs::path> files;
  for (const char* root : {FPRM_MESHES_DIR, FPRM_TEST_DATA_DIR})
    for (const auto& entry : fs::recursive_directory_iterator(root))
      if (entry.is_regular_file() && entry.path().extension() == ".off")
        files.push_back(entry.path());
  return files;
}

TEST(OffReader, AgreesWithCgalOnTheBundledMeshes) {
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  const std::vector<fs::path> files = bundled_off_files();
  EXPECT_GE(files.size(), 10u);
  for (const fs::path& file : files) {
    std::vector<Point> cgal_points;
    Polygons cgal_polygons;
    ASSERT_TRUE(CGAL::IO::read_polygon_soup(file.string(), cgal_points, cgal_polygons)) << file;
    const PolygonSoup soup = read_off(file.string(), fs::file_size(file));
    ASSERT_EQ(soup.points.size(), cgal_points.size()) << file;
    for (std::size_t v = 0; v < cgal_points.size(); ++v) {
      EXPECT_EQ(soup.points[v].x(), cgal_points[v].x()) << file << " vertex " << v;
      EXPECT_EQ(soup.points[v].y(), cgal_points[v].y()) << file << " vertex " << v;
      EXPECT_EQ(soup.points[v].z(), cgal_points[v].z()) << file << " vertex " << v;
    }
    EXPECT_EQ(soup.polygons, cgal_polygons) << file;
  }
}

}  // namespace
}  // namespace fprm
