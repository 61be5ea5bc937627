#pragma once
/// Paths that `fprm validate` refused during `fprm bench`, kept for whoever reads the benchmark
/// (docs/commands.md, "fprm bench").

#include <string>

namespace fprm::cli {

struct RefusedPath {
  std::string kept;           ///< the kept path file, or "nowhere: " and why it could not be kept
  std::string first_problem;  ///< "waypoint I: ..." from the report, or that it has none
};

/// FILE.refused beside the log FILE.log.
std::string refused_directory(const std::string& log);

/// Copies `path_file` to DIRECTORY/PLANNER.seedS.path.json and the validator's `--json` report
/// `report_file` to DIRECTORY/PLANNER.seedS.validate.json (each ':' written '-'), each
/// atomically, creating the directory. Never throws: a benchmark records its run whether or not
/// the path could be kept.
RefusedPath keep_refused_path(const std::string& directory, const std::string& planner, int seed,
                              const std::string& path_file, const std::string& report_file);

}  // namespace fprm::cli
