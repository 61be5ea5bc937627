#include "meshes/generator/scene_json.hpp"

#include <string>

namespace fprm::meshgen {

using nlohmann::ordered_json;

void write_json(std::ostream& out, const ordered_json& value, int indent) {
  const std::string pad(indent, ' '), inner(indent + 2, ' ');
  const auto flat = [](const ordered_json& v) {
    for (const auto& element : v)
      if (element.is_structured()) return false;
    return true;
  };
  if (value.is_object() && !value.empty()) {
    out << "{\n";
    bool first = true;
    for (const auto& [key, member] : value.items()) {
      out << (first ? "" : ",\n") << inner << ordered_json(key).dump() << ": ";
      write_json(out, member, indent + 2);
      first = false;
    }
    out << '\n' << pad << '}';
  } else if (value.is_array() && !value.empty() && !flat(value)) {
    out << "[\n";
    for (std::size_t i = 0; i < value.size(); ++i) {
      out << (i ? ",\n" : "") << inner;
      write_json(out, value[i], indent + 2);
    }
    out << '\n' << pad << ']';
  } else if (value.is_array()) {
    out << '[';
    for (std::size_t i = 0; i < value.size(); ++i) out << (i ? ", " : "") << value[i].dump();
    out << ']';
  } else {
    out << value.dump();
  }
}

ordered_json array3(const Eigen::Vector3d& v) { return ordered_json::array({v.x(), v.y(), v.z()}); }

ordered_json configuration_json(const Grasp& grasp, const Eigen::Vector3d& translation,
                                const Eigen::Vector3d& rotation,
                                const std::optional<ControlPoints>& control_points) {
  ordered_json object = {{"grasp", {grasp.x1, grasp.x3, grasp.theta}},
                         {"translation", array3(translation)},
                         {"rotation", array3(rotation)}};
  if (control_points) {
    ordered_json points = ordered_json::array();
    for (Eigen::Index i = 0; i < control_points->cols(); ++i)
      points.push_back({(*control_points)(0, i), 0.0, (*control_points)(1, i)});
    object["control_points"] = points;
  }
  return object;
}

}  // namespace fprm::meshgen
