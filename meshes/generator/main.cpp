/// fprm_generate_meshes OUTPUT_DIR: writes the bundled assemblies (pipes, box, slot) as
/// OUTPUT_DIR/<assembly>/<piece>.off plus OUTPUT_DIR/<assembly>/scene.json. Deterministic: the
/// same program writes the same bytes. Run through scripts/generate-meshes.

#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <ostream>
#include <string>

#include "meshes/generator/assemblies.hpp"

namespace {

// JSON with every array of numbers on one line, so a scene file reads like FORMATS.md.
void write_json(std::ostream& out, const nlohmann::ordered_json& value, int indent) {
  const std::string pad(indent, ' '), inner(indent + 2, ' ');
  const auto flat = [](const nlohmann::ordered_json& v) {
    for (const auto& element : v)
      if (element.is_structured()) return false;
    return true;
  };
  if (value.is_object() && !value.empty()) {
    out << "{\n";
    bool first = true;
    for (const auto& [key, member] : value.items()) {
      out << (first ? "" : ",\n") << inner << nlohmann::ordered_json(key).dump() << ": ";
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

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fprm_generate_meshes OUTPUT_DIR\n";
    return 2;
  }
  try {
    const std::filesystem::path root = argv[1];
    for (const auto& make : {fprm::meshgen::pipes_assembly, fprm::meshgen::box_assembly,
                             fprm::meshgen::slot_assembly}) {
      const fprm::meshgen::Assembly assembly = make();
      const std::filesystem::path dir = root / assembly.name;
      std::filesystem::create_directories(dir);
      std::size_t triangles = 0;
      for (const fprm::meshgen::Piece& piece : assembly.pieces) {
        fprm::meshgen::write_off(piece.mesh, (dir / (piece.name + ".off")).string());
        triangles += piece.mesh.triangles.size();
      }
      std::ofstream scene(dir / "scene.json", std::ios::binary | std::ios::trunc);
      write_json(scene, assembly.scene, 0);
      scene << '\n';
      if (!scene) throw std::runtime_error("cannot write " + (dir / "scene.json").string());
      std::cout << assembly.name << ": " << assembly.pieces.size() << " pieces, " << triangles
                << " triangles\n";
    }
  } catch (const std::exception& error) {
    std::cerr << "fprm_generate_meshes: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
