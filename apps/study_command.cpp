// fprm study: design studies (docs/study.md) are Python (fprm.study, with its local and Dask
// runners); this subcommand runs `python3 -m fprm.study` with the package fprm was built or
// installed with, passing every argument through.

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "apps/child_process.hpp"
#include "apps/command.hpp"
#include "apps/exit_codes.hpp"
#include "fprm/geometry/input_error.hpp"

namespace fprm::cli {

namespace {

namespace fs = std::filesystem;

// The installed package sits at PREFIX/FPRM_PYTHON_INSTALL_DIR, the executable at PREFIX/bin.
std::string package_directory() {
#if defined(FPRM_PYTHON_INSTALL_DIR) && defined(FPRM_PYTHON_BUILD_DIR)
  const fs::path installed =
      fs::path(own_executable()).parent_path().parent_path() / FPRM_PYTHON_INSTALL_DIR;
  if (fs::exists(installed / "fprm" / "study.py")) return installed.string();
  if (fs::exists(fs::path(FPRM_PYTHON_BUILD_DIR) / "fprm" / "study.py"))
    return FPRM_PYTHON_BUILD_DIR;
#endif
  return "";
}

int run_study(const std::vector<std::string>& arguments) {
  const std::string package = package_directory();
#ifdef FPRM_PYTHON_EXECUTABLE
  const std::string python = FPRM_PYTHON_EXECUTABLE;
#else
  const std::string python;
#endif
  if (package.empty() || python.empty())
    throw InputError("", "study", "",
                     "needs fprm's Python package, which this fprm was built without "
                     "(install pybind11-dev and rebuild; docs/python.md)");
  const char* old_path = std::getenv("PYTHONPATH");
  const std::string path = old_path && *old_path ? package + ":" + old_path : package;
  ::setenv("PYTHONPATH", path.c_str(), 1);
  std::vector<std::string> words = {python, "-m", "fprm.study"};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  ::execv(python.c_str(), argv.data());
  throw std::runtime_error("cannot run " + python + ": " + std::strerror(errno));
}

}  // namespace

void add_study_command(CLI::App& app, Action& action) {
  CLI::App* command = app.add_subcommand(
      "study",
      "Design studies: scenes x parameter grid x seeds, one CSV row per run, on local cores or "
      "a Dask cluster (python3 -m fprm.study; 'fprm study run --help', docs/study.md)");
  command->prefix_command();
  command->set_help_flag();
  command->callback([command, &action] {
    action = [arguments = command->remaining()] { return run_study(arguments); };
  });
}

}  // namespace fprm::cli
