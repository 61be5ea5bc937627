#include "fprm/io/json_reader.hpp"

#include <gtest/gtest.h>

#include "fprm/geometry/input_error.hpp"

namespace fprm {
namespace {

// The field and reason of the InputError that `action` throws ("" if none).
template <typename Action>
std::pair<std::string, std::string> error_of(Action action) {
  try {
    action();
  } catch (const InputError& error) {
    return {error.field(), error.reason()};
  }
  return {"", ""};
}

TEST(JsonReader, ReadsTypedMembersWithKeyPaths) {
  const auto json = nlohmann::json::parse(R"({"a": 1.5, "n": 3, "s": "x", "v": [1, 2, 3],
                                               "o": {"b": 2}})");
  const JsonObjectReader reader(json, "f.json", "");
  EXPECT_DOUBLE_EQ(reader.number("a"), 1.5);
  EXPECT_EQ(reader.integer("n"), 3);
  EXPECT_EQ(reader.string("s"), "x");
  EXPECT_EQ(reader.vector3("v"), Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(reader.object("o").number("b"), 2.0);
  EXPECT_EQ(reader.object("o").key_path("b"), "o.b");
  EXPECT_FALSE(reader.optional_number("missing").has_value());
}

TEST(JsonReader, NamesTheKeyOfEveryKindOfError) {
  const auto json = nlohmann::json::parse(R"({"a": "text", "n": 2.5, "v": [1, 2],
                                               "o": {"typo": 1}})");
  const JsonObjectReader reader(json, "f.json", "scene");
  EXPECT_EQ(error_of([&] { reader.number("a"); }).first, "scene.a");
  EXPECT_EQ(error_of([&] { reader.integer("n"); }).first, "scene.n");
  EXPECT_EQ(error_of([&] { reader.vector3("v"); }).first, "scene.v");
  EXPECT_EQ(error_of([&] { reader.number("missing"); }).second, "is required but missing");
  EXPECT_EQ(error_of([&] { reader.object("o").reject_unknown_keys({"b"}); }).first, "scene.o.typo");
}

TEST(JsonReader, BadTextAndMissingFilesNameTheSource) {
  try {
    parse_json_text("{\"a\": ", "broken.json");
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "broken.json");
  }
  try {
    read_json_file("/nonexistent/fprm.json", kMaxJsonFileBytes);
    FAIL();
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "/nonexistent/fprm.json");
  }
}

}  // namespace
}  // namespace fprm
