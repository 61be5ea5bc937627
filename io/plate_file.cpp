#include "fprm/io/plate_file.hpp"

#include "fprm/geometry/input_error.hpp"
#include "fprm/geometry/input_limits.hpp"
#include "fprm/io/json_reader.hpp"
#include "fprm/mechanics/control_point_choice.hpp"

namespace fprm {

namespace {

// Ten times diamond's 1.2e12 Pa: anything stiffer is a unit slip (GPa for Pa, say), and the
// energies it gives would leave the range the solver's tolerances are made for.
constexpr double kMaxYoungsModulus = 1e13;

Material parse_material(const JsonObjectReader& reader) {
  const bool named = reader.has("material");
  const bool numeric =
      reader.has("youngs_modulus") || reader.has("poisson_ratio") || reader.has("yield_strain");
  if (named && numeric)
    reader.fail("material",
                "give either a material name or youngs_modulus, poisson_ratio and "
                "yield_strain, not both");
  if (named) {
    const std::string name = reader.string("material");
    if (auto material = material_preset(name)) return *material;
    std::string known;
    for (const std::string& preset : material_preset_names())
      known += (known.empty() ? "" : ", ") + preset;
    reader.fail("material", "unknown material (known: " + known + ")");
  }
  if (!numeric)
    reader.fail("material", "is required (or youngs_modulus, poisson_ratio and yield_strain)");
  return Material{reader.number("youngs_modulus"), reader.number("poisson_ratio"),
                  reader.number("yield_strain"), ""};
}

PlateModel parse_model(const JsonObjectReader& reader) {
  const std::optional<std::string> name = reader.optional_string("model");
  if (!name) return PlateModel::bezier;
  for (const PlateModel model : {PlateModel::bezier, PlateModel::elastica})
    if (*name == to_string(model)) return model;
  reader.fail("model", "unknown model (known: bezier, elastica)");
}

}  // namespace

PlateSpec parse_plate(const nlohmann::json& object, const std::string& source,
                      const std::string& path) {
  const JsonObjectReader reader(object, source, path);
  reader.reject_unknown_keys({"length", "width", "thickness", "control_points", "material",
                              "youngs_modulus", "poisson_ratio", "yield_strain", "model"});
  PlateSpec spec;
  Plate& plate = spec.plate;
  plate.length = reader.number("length");
  plate.width = reader.number("width");
  plate.thickness = reader.number("thickness");
  plate.material = parse_material(reader);
  plate.model = parse_model(reader);
  for (const char* key : {"length", "width", "thickness"})
    if (!(reader.number(key) <= limits::kMaxCoordinate)) reader.fail(key, "must be at most 1e6 m");
  if (reader.has("youngs_modulus") && !(reader.number("youngs_modulus") <= kMaxYoungsModulus))
    reader.fail("youngs_modulus", "must be at most 1e13 Pa");
  const std::optional<int> count = reader.optional_integer("control_points");
  if (count && *count > kMaxControlPoints)
    reader.fail("control_points", "must be at most " + std::to_string(kMaxControlPoints));
  spec.control_points_given = count.has_value();
  // Validate the physical parameters before the count rule uses them.
  plate.control_points = count.value_or(5);
  try {
    validate(plate);
  } catch (const InputError& error) {
    throw InputError(source, reader.key_path(error.field()), error.value(), error.reason());
  }
  if (!count) plate.control_points = default_control_points(plate);
  if (plate.control_points > kMaxControlPoints)
    reader.fail("thickness", "makes the plate so thin that it needs " +
                                 std::to_string(plate.control_points) +
                                 " control points, more than the " +
                                 std::to_string(kMaxControlPoints) + " fprm can validate");
  return spec;
}

PlateSpec read_plate_file(const std::string& path) {
  const nlohmann::json document = read_json_file(path, kMaxSceneFileBytes);
  if (document.is_object() && document.contains("plate"))
    return parse_plate(document["plate"], path, "plate");
  return parse_plate(document, path, "");
}

nlohmann::json plate_to_json(const Plate& plate) {
  nlohmann::json object = {{"length", plate.length},
                           {"width", plate.width},
                           {"thickness", plate.thickness},
                           {"control_points", plate.control_points},
                           {"youngs_modulus", plate.material.youngs_modulus},
                           {"poisson_ratio", plate.material.poisson_ratio},
                           {"yield_strain", plate.material.yield_strain}};
  // Written only when it is not the default, so that Bézier files stay as they were.
  if (plate.model != PlateModel::bezier) object["model"] = to_string(plate.model);
  return object;
}

}  // namespace fprm
