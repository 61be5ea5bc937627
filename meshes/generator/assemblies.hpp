#pragma once
/// The three bundled assemblies (meshes/pipes, meshes/box, meshes/slot) with their scenes.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "meshes/generator/mesh_builder.hpp"

namespace fprm::meshgen {

/// One closed obstacle solid, written to `<name>.off`.
struct Piece {
  std::string name;
  TriangleMesh mesh;
};

/// An assembly: its directory name under meshes/, its pieces, and its `fprm-scene` document
/// (docs/scene-format.md) whose obstacles list every piece's file.
struct Assembly {
  std::string name;
  std::vector<Piece> pieces;
  nlohmann::ordered_json scene;
};

/// A car-like pipe assembly (paper Figure 3): 13 tubes and 3 brackets around a curved channel
/// that holds a spring-steel belt bent into a quarter circle.
Assembly pipes_assembly();

/// A closed box with lids and a narrow slot in one wall (paper Figure 4); inside it an aluminium
/// plate fits only bent into a U.
Assembly box_assembly();

/// A wall with an opening and a short chamber behind it, for fast tests: the belt fits inside
/// only bent into a U.
Assembly slot_assembly();

}  // namespace fprm::meshgen
