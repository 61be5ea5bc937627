// One fprm JSON reader on arbitrary bytes (the reader is chosen at build time by
// FPRM_FUZZ_READER: scene, plate, path or roadmap). Bad input must end as an InputError; any
// other exception, a crash, a leak or a sanitizer report is a bug.

#include <string>

#include "fprm/geometry/input_error.hpp"
#include "fprm/io/path_file.hpp"
#include "fprm/io/planner_settings.hpp"
#include "fprm/io/plate_file.hpp"
#include "fprm/io/roadmap_file.hpp"
#include "fprm/io/scene_file.hpp"
#include "fuzz/fuzz_input.hpp"

namespace {

/// What a roadmap must have been built for: the open scene's context.
const fprm::RoadmapContext& open_scene_context() {
  static const fprm::RoadmapContext context = [] {
    const fprm::Scene scene = fprm::read_scene(fprm::fuzz::open_scene());
    const fprm::PlannerSettings settings =
        fprm::parse_planner_settings(scene.planner, scene.path, scene.plate, scene.workspace);
    return fprm::roadmap_context(scene, settings.options, fprm::SolveOptions{});
  }();
  return context;
}

void read(const std::string& file) {
  const std::string reader = FPRM_FUZZ_READER;
  if (reader == "scene") fprm::read_scene(file);
  if (reader == "plate") fprm::read_plate_file(file);
  if (reader == "path") fprm::read_path_file(file);
  if (reader == "roadmap") fprm::read_roadmap_file(file, open_scene_context());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (std::string(FPRM_FUZZ_READER) == "roadmap") open_scene_context();  // outside the try
  try {
    read(fprm::fuzz::input_file(data, size, "input.json"));
  } catch (const fprm::InputError&) {
  }
  return 0;
}
