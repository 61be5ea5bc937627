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
#include "meshes/generator/scene_json.hpp"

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
      fprm::meshgen::write_json(scene, assembly.scene);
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
