#pragma once
// One directory per hostile-input case, holding every file the case's command may read or
// write, with helpers to write the inputs: a copy of the open test scene (tests/data/open_scene)
// and of a path and a roadmap planned on it once per test run, each optionally damaged.

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/apps/cli_runner.hpp"

namespace fprm::test {

/// A path and a roadmap planned once on the open scene, shared by every case.
struct PlannedFiles {
  std::string path_text, roadmap_text;
};
const PlannedFiles& planned_files();

class HostileWorkspace {
 public:
  explicit HostileWorkspace(const std::string& name);

  const std::filesystem::path& dir() const { return dir_; }
  /// Absolute path of `name` inside the case directory (not created).
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  /// Writes `text` to `name`; returns its absolute path.
  std::string file(const std::string& name, const std::string& text) const;
  std::string fifo(const std::string& name) const;
  std::string directory(const std::string& name) const;
  std::string symlink(const std::string& name, const std::string& target) const;

  /// The open scene as scene.json (its cube as cube.off beside it), after `change`.
  std::string scene(const std::function<void(nlohmann::json&)>& change = {}) const;
  /// The planned path as path.json, after `change`.
  std::string path(const std::function<void(nlohmann::json&)>& change = {}) const;
  /// The planned roadmap as roadmap.json, after `change` of its text.
  std::string roadmap(const std::function<void(std::string&)>& change = {}) const;

  /// Every regular file under the directory and its content: what a refused run must not touch.
  std::map<std::string, std::string> snapshot() const;

 private:
  std::filesystem::path dir_;
};

}  // namespace fprm::test
