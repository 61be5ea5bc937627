#pragma once
/// Generated scene families with a witness path by construction (bench/scenes/generated/
/// README.md): the witness, a quasi-static motion of stable equilibria, is built first; the
/// obstacles are then placed so that the plate's solid keeps at least `margin` from them all
/// along it. Reproducible: the same family, seed and margin give the same bytes from the same
/// build.

#include <cstdint>
#include <string>
#include <vector>

#include "fprm/planning/configuration.hpp"
#include "meshes/generator/assemblies.hpp"

namespace fprm::meshgen {

/// The family names: slot, box, pipes, openings, clutter, cavity.
const std::vector<std::string>& scene_family_names();

/// The margin (m) of an instance whose margin is not given: 20, 8 and 3 mm in turn by seed.
double default_family_margin(std::uint64_t seed);

/// One instance: the assembly (pieces and scene document), the witness waypoints (the scene's
/// start first, its goal last, at most the scene's resolution apart) and what made it.
struct GeneratedScene {
  Assembly assembly;
  Plate plate;
  std::vector<Configuration> witness;
  std::string family;
  std::uint64_t seed = 0;
  double margin = 0.0;  ///< m: the least distance the witness keeps between solid and obstacles
};

/// Builds instance `seed` of `family`. Throws std::invalid_argument for an unknown family or a
/// margin outside (0, 0.1] m.
GeneratedScene generate_scene(const std::string& family, std::uint64_t seed, double margin);

}  // namespace fprm::meshgen
