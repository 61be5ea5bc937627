/// fprm_generate_scenes FAMILY SEED OUTPUT_DIR [--margin M]: writes instance SEED of a generated
/// scene family (bench/scenes/generated/README.md) as OUTPUT_DIR/scene.json, its obstacle meshes
/// OUTPUT_DIR/<piece>.off, its witness path OUTPUT_DIR/witness.json (check it with
/// `fprm validate OUTPUT_DIR/scene.json OUTPUT_DIR/witness.json`) and OUTPUT_DIR/instance.json
/// (family, seed, margin). Deterministic. Exit codes: 0, 1 generation failed, 2 bad arguments.

#include <charconv>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>

#include "fprm/io/path_file.hpp"
#include "meshes/generator/scene_families.hpp"
#include "meshes/generator/scene_json.hpp"

namespace {

void write_document(const std::filesystem::path& file, const nlohmann::ordered_json& document) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  fprm::meshgen::write_json(out, document);
  out << '\n';
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

int usage(const std::string& why) {
  std::cerr << "fprm_generate_scenes: " << why
            << "\nusage: fprm_generate_scenes FAMILY SEED OUTPUT_DIR [--margin M]\nfamilies:";
  for (const std::string& name : fprm::meshgen::scene_family_names()) std::cerr << ' ' << name;
  std::cerr << '\n';
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4 && argc != 6) return usage("wrong number of arguments");
  const std::string family = argv[1];
  const std::string_view seed_text = argv[2];
  std::uint64_t seed = 0;
  const auto [end, error] =
      std::from_chars(seed_text.data(), seed_text.data() + seed_text.size(), seed);
  if (error != std::errc() || end != seed_text.data() + seed_text.size())
    return usage("SEED '" + std::string(seed_text) + "' is not a whole number");
  double margin = fprm::meshgen::default_family_margin(seed);
  if (argc == 6) {
    if (std::string_view(argv[4]) != "--margin")
      return usage("unknown flag " + std::string(argv[4]));
    try {
      std::size_t used = 0;
      margin = std::stod(argv[5], &used);
      if (used != std::string_view(argv[5]).size()) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      return usage("--margin '" + std::string(argv[5]) + "' is not a number");
    }
  }
  try {
    const fprm::meshgen::GeneratedScene scene = fprm::meshgen::generate_scene(family, seed, margin);
    const std::filesystem::path dir = argv[3];
    std::filesystem::create_directories(dir);
    std::size_t triangles = 0;
    for (const fprm::meshgen::Piece& piece : scene.assembly.pieces) {
      fprm::meshgen::write_off(piece.mesh, (dir / (piece.name + ".off")).string());
      triangles += piece.mesh.triangles.size();
    }
    write_document(dir / "scene.json", scene.assembly.scene);
    write_document(dir / "instance.json",
                   {{"family", scene.family}, {"seed", scene.seed}, {"margin", scene.margin}});
    fprm::PathFile witness{scene.plate,
                           scene.witness,
                           {{"status", "witness"},
                            {"family", scene.family},
                            {"seed", scene.seed},
                            {"margin", scene.margin}},
                           {}};
    fprm::write_path_file((dir / "witness.json").string(), witness);
    std::cout << scene.family << ' ' << scene.seed << ": margin " << scene.margin << " m, "
              << scene.assembly.pieces.size() << " pieces, " << triangles << " triangles, "
              << scene.witness.size() << " witness waypoints\n";
  } catch (const std::invalid_argument& bad) {
    return usage(bad.what());
  } catch (const std::exception& failure) {
    std::cerr << "fprm_generate_scenes: " << failure.what() << '\n';
    return 1;
  }
  return 0;
}
