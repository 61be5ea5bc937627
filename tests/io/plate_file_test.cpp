#include "fprm/io/plate_file.hpp"

#include <gtest/gtest.h>

#include "fprm/geometry/input_error.hpp"

namespace fprm {
namespace {

using nlohmann::json;

json belt() {
  return json::parse(
      R"({"length": 0.5, "width": 0.06, "thickness": 0.0005, "material": "spring_steel"})");
}

// The error parse_plate throws for `object`, or an empty one if it throws none.
InputError error_of(const json& object) {
  try {
    parse_plate(object, "plate.json", "plate");
  } catch (const InputError& error) {
    return error;
  }
  return InputError("", "", "", "");
}

TEST(PlateFile, ModelIsBezierByDefaultAndElasticaWhenAsked) {
  EXPECT_EQ(parse_plate(belt(), "plate.json", "").plate.model, PlateModel::bezier);
  json elastica = belt();
  elastica["model"] = "elastica";
  EXPECT_EQ(parse_plate(elastica, "plate.json", "").plate.model, PlateModel::elastica);
  json bezier = belt();
  bezier["model"] = "bezier";
  EXPECT_EQ(parse_plate(bezier, "plate.json", "").plate.model, PlateModel::bezier);
}

TEST(PlateFile, UnknownOrMistypedModelNamesFileKeyAndValue) {
  json rod = belt();
  rod["model"] = "rod";
  const InputError unknown = error_of(rod);
  EXPECT_EQ(unknown.source(), "plate.json");
  EXPECT_EQ(unknown.field(), "plate.model");
  EXPECT_NE(unknown.value().find("rod"), std::string::npos);
  EXPECT_NE(std::string(unknown.what()).find("bezier, elastica"), std::string::npos);
  json number = belt();
  number["model"] = 2;
  EXPECT_EQ(error_of(number).field(), "plate.model");
}

// Bézier plates are written as before (no model key); an elastica plate says so and reads back.
TEST(PlateFile, ModelIsWrittenOnlyWhenItIsNotTheDefault) {
  const Plate bezier = parse_plate(belt(), "", "").plate;
  EXPECT_FALSE(plate_to_json(bezier).contains("model"));
  json object = belt();
  object["model"] = "elastica";
  const json written = plate_to_json(parse_plate(object, "", "").plate);
  EXPECT_EQ(written["model"], "elastica");
  EXPECT_EQ(parse_plate(written, "", "").plate.model, PlateModel::elastica);
}

}  // namespace
}  // namespace fprm
