#pragma once
// Runs the fprm executable (path from the FPRM_EXECUTABLE compile definition) as a user would,
// capturing its exit code, stdout and stderr.

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fprm::test {

struct CommandOutput {
  int exit_code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// `arguments` is appended to the executable path as shell words (quote them yourself); the
/// command runs in `working_directory` when one is given.
inline CommandOutput run_fprm(const std::string& arguments,
                              const std::string& working_directory = "") {
  namespace fs = std::filesystem;
  static int counter = 0;
  const fs::path base = fs::temp_directory_path() / ("fprm_cli_" + std::to_string(::getpid()) +
                                                     "_" + std::to_string(counter++));
  const std::string command =
      (working_directory.empty() ? "" : "cd " + working_directory + " && ") +
      std::string(FPRM_EXECUTABLE) + " " + arguments + " >" + base.string() + ".out 2>" +
      base.string() + ".err </dev/null";
  const int status = std::system(command.c_str());
  CommandOutput output;
  output.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  output.out = slurp(base.string() + ".out");
  output.err = slurp(base.string() + ".err");
  fs::remove(base.string() + ".out");
  fs::remove(base.string() + ".err");
  return output;
}

/// The small open scene of tests/data/open_scene (see its README): fprm plans it in < 1 s.
inline std::string open_scene() {
  return std::string(FPRM_TEST_DATA_DIR) + "/open_scene/scene.json";
}

/// Writes `text` to a fresh file under the temp directory and returns its path.
inline std::string temp_file(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() /
                    ("fprm_cli_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path.string();
}

}  // namespace fprm::test
