// Plans a scene file and writes the path, as `fprm plan SCENE --out PATH` does, through the
// library facade (docs/library.md): plan_scene, then write_path_file.
#include <fprm/fprm.hpp>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: plan_scene SCENE.json PATH.json\n";
    return 2;
  }
  try {
    const fprm::Scene scene = fprm::read_scene(argv[1]);
    fprm::PlanRequest request;  // the scene's seed and budget, all cores
    request.progress = [](const fprm::PlannerStats& stats) {
      std::cerr << "\r" << stats.nodes << " nodes" << std::flush;
    };
    const fprm::PlanResult result = fprm::plan_scene(scene, request);
    std::cerr << "\n";
    if (!result.solved()) {
      std::cerr << "no path: " << fprm::to_string(result.status) << "\n";
      return 3;
    }
    fprm::write_path_file(argv[2], result.path_file());
    std::cout << result.path.size() << " waypoints, certified clearance "
              << result.certified_clearance << " m, " << result.stats["equilibria"]
              << " equilibria\n";
    return 0;
  } catch (const fprm::InputError& error) {
    std::cerr << error.what() << "\n";
    return 2;
  }
}
