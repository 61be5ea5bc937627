// PLY meshes as CAD tools and scanners write them: x, y, z of every PLY scalar type, in ASCII
// and both binary byte orders, with extra properties and elements around them, come back as
// the same triangles; values that do not fit their declared type are refused by name.

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/mesh_reader.hpp"
#include "tests/geometry/temp_mesh_file.hpp"

namespace fprm {
namespace {

namespace fs = std::filesystem;

enum class Format { ascii, little, big };

struct Case {
  const char* type;
  Format format;
};

std::string format_name(Format format) {
  if (format == Format::ascii) return "ascii";
  return format == Format::little ? "binary_little_endian" : "binary_big_endian";
}

/// Appends `value` as the binary `type` in `format`'s byte order.
void put(std::string& out, const std::string& type, double value, Format format) {
  unsigned char raw[8] = {};
  int bytes = 0;
  const auto store = [&]<typename T>(T v) {
    std::memcpy(raw, &v, sizeof v);
    bytes = sizeof v;
  };
  if (type == "char") store(static_cast<std::int8_t>(value));
  if (type == "uchar") store(static_cast<std::uint8_t>(value));
  if (type == "short") store(static_cast<std::int16_t>(value));
  if (type == "ushort") store(static_cast<std::uint16_t>(value));
  if (type == "int") store(static_cast<std::int32_t>(value));
  if (type == "uint") store(static_cast<std::uint32_t>(value));
  if (type == "float") store(static_cast<float>(value));
  if (type == "double") store(value);
  ASSERT_GT(bytes, 0) << type;
  // Byte by byte: GCC 12 warns, wrongly, that a vectorized std::reverse of `raw` writes past it.
  const bool swap = (format == Format::big) != (std::endian::native == std::endian::big);
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>(raw[swap ? bytes - 1 - i : i]));
}

// A unit tetrahedron scaled by 2 and shifted by -1 on x for the signed types (so that a sign
// error shows), with a colour per vertex and an edge element that the reader must skip.
const double kSignedX[4] = {-1, 1, -1, -1};
const double kUnsignedX[4] = {0, 2, 0, 0};
const double kY[4] = {0, 0, 2, 0};
const double kZ[4] = {0, 0, 0, 2};
const int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

bool is_signed(const std::string& type) { return type[0] != 'u'; }

std::string tetrahedron_ply(const std::string& type, Format format) {
  std::string text = "ply\r\nformat " + format_name(format) +
                     " 1.0\ncomment written by a test\nelement vertex 4\nproperty " + type +
                     " x\nproperty uchar red\nproperty " + type + " y\nproperty " + type +
                     " z\nelement face 4\nproperty list uchar " +
                     (is_signed(type) ? "int" : "uint") +
                     " vertex_indices\nproperty list uchar float texcoord\nelement edge 1\n"
                     "property int vertex1\nproperty int vertex2\nend_header\n";
  const double* x = is_signed(type) ? kSignedX : kUnsignedX;
  for (int v = 0; v < 4; ++v) {
    if (format == Format::ascii) {
      text += std::to_string(int(x[v])) + " 255 " + std::to_string(int(kY[v])) + " " +
              std::to_string(int(kZ[v])) + "\n";
      continue;
    }
    put(text, type, x[v], format);
    put(text, "uchar", 255, format);
    put(text, type, kY[v], format);
    put(text, type, kZ[v], format);
  }
  for (const auto& face : kFaces) {
    if (format == Format::ascii) {
      text += "3 " + std::to_string(face[0]) + " " + std::to_string(face[1]) + " " +
              std::to_string(face[2]) + " 2 0.5 0.25\n";
      continue;
    }
    put(text, "uchar", 3, format);
    for (int index : face) put(text, is_signed(type) ? "int" : "uint", index, format);
    put(text, "uchar", 2, format);
    put(text, "float", 0.5, format);
    put(text, "float", 0.25, format);
  }
  if (format == Format::ascii) {
    text += "0 1\n";
  } else {
    put(text, "int", 0, format);
    put(text, "int", 1, format);
  }
  return text;
}

class PlyCoordinates : public ::testing::TestWithParam<Case> {};

TEST_P(PlyCoordinates, ReadsTheSameTetrahedron) {
  const Case c = GetParam();
  const std::string file =
      test::write_temp_mesh(std::string(c.type) + "_" + format_name(c.format) + ".ply",
                            tetrahedron_ply(c.type, c.format));
  const TriangleMesh mesh = read_mesh(file);
  fs::remove(file);
  ASSERT_EQ(mesh.vertices.rows(), 4);
  ASSERT_EQ(mesh.faces.rows(), 4);
  const double* x = is_signed(c.type) ? kSignedX : kUnsignedX;
  for (int v = 0; v < 4; ++v) {
    EXPECT_EQ(mesh.vertices(v, 0), x[v]) << "vertex " << v;
    EXPECT_EQ(mesh.vertices(v, 1), kY[v]) << "vertex " << v;
    EXPECT_EQ(mesh.vertices(v, 2), kZ[v]) << "vertex " << v;
  }
  for (int f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(mesh.faces(f, k), kFaces[f][k]) << "face " << f;
}

std::vector<Case> every_type_and_format() {
  std::vector<Case> cases;
  for (const char* type : {"char", "uchar", "short", "ushort", "int", "uint", "float", "double"})
    for (Format format : {Format::ascii, Format::little, Format::big})
      cases.push_back({type, format});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(TypesAndFormats, PlyCoordinates,
                         ::testing::ValuesIn(every_type_and_format()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.type) + "_" +
                                  format_name(info.param.format);
                         });

/// The message of read_mesh's InputError for `text`, or "" if it reads.
std::string refusal(const std::string& name, const std::string& text) {
  return test::refusal(name, text, read_mesh);
}

const char* kIntHeader =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty uchar x\nproperty uchar y\n"
    "property uchar z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

TEST(PlyValues, AValueOutsideItsTypeIsRefusedByName) {
  const std::string message =
      refusal("uchar_range.ply", std::string(kIntHeader) + "0 0 0\n256 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find("vertex 1 x"), std::string::npos) << message;
  EXPECT_NE(message.find("256"), std::string::npos) << message;
  EXPECT_NE(message.find("uchar"), std::string::npos) << message;
}

TEST(PlyValues, AFractionForAnIntegerIsRefused) {
  const std::string message =
      refusal("uchar_fraction.ply", std::string(kIntHeader) + "0 0 0\n1.5 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_NE(message.find("1.5"), std::string::npos) << message;
}

TEST(PlyValues, ANegativeIndexIsRefused) {
  const std::string message =
      refusal("negative_index.ply", std::string(kIntHeader) + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n");
  EXPECT_NE(message.find("face 0 vertex_indices"), std::string::npos) << message;
  EXPECT_NE(message.find("-1"), std::string::npos) << message;
}

TEST(PlyValues, AListLongerThanTheFileIsATruncation) {
  const std::string message =
      refusal("long_list.ply", std::string(kIntHeader) + "0 0 0\n1 0 0\n0 1 0\n200 0 1 2\n");
  EXPECT_NE(message.find("face 0 vertex_indices"), std::string::npos) << message;
  EXPECT_NE(message.find("ends"), std::string::npos) << message;
}

TEST(PlyValues, MissingCoordinatesAreNamed) {
  const std::string message =
      refusal("no_z.ply",
              "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
              "end_header\n0 0\n");
  EXPECT_NE(message.find("property z"), std::string::npos) << message;
}

}  // namespace
}  // namespace fprm
