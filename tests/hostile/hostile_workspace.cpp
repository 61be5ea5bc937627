#include "tests/hostile/hostile_workspace.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

namespace fprm::test {

namespace fs = std::filesystem;

namespace {

fs::path suite_root() {
  static const fs::path root = [] {
    const fs::path path =
        fs::temp_directory_path() / ("fprm_hostile_" + std::to_string(::getpid()));
    fs::remove_all(path);
    fs::create_directories(path);
    return path;
  }();
  return root;
}

}  // namespace

const PlannedFiles& planned_files() {
  static const PlannedFiles files = [] {
    const HostileWorkspace planned("planned");
    const std::string scene = planned.scene();
    const auto run = run_fprm("plan " + scene + " --quiet --out " + planned.at("path.json") +
                              " --roadmap " + planned.at("roadmap.json"));
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return PlannedFiles{slurp(planned.at("path.json")), slurp(planned.at("roadmap.json"))};
  }();
  return files;
}

HostileWorkspace::HostileWorkspace(const std::string& name) : dir_(suite_root() / name) {
  fs::remove_all(dir_);
  fs::create_directories(dir_);
}

std::string HostileWorkspace::file(const std::string& name, const std::string& text) const {
  std::ofstream(dir_ / name, std::ios::binary) << text;
  return at(name);
}

std::string HostileWorkspace::fifo(const std::string& name) const {
  ::mkfifo(at(name).c_str(), 0600);
  return at(name);
}

std::string HostileWorkspace::directory(const std::string& name) const {
  fs::create_directories(dir_ / name);
  return at(name);
}

std::string HostileWorkspace::symlink(const std::string& name, const std::string& target) const {
  fs::create_symlink(target, dir_ / name);
  return at(name);
}

std::string HostileWorkspace::scene(const std::function<void(nlohmann::json&)>& change) const {
  const fs::path source = fs::path(open_scene()).parent_path();
  fs::copy_file(source / "cube.off", dir_ / "cube.off", fs::copy_options::overwrite_existing);
  nlohmann::json scene = nlohmann::json::parse(slurp(open_scene()));
  if (change) change(scene);
  return file("scene.json", scene.dump(1));
}

std::string HostileWorkspace::path(const std::function<void(nlohmann::json&)>& change) const {
  nlohmann::json path = nlohmann::json::parse(planned_files().path_text);
  if (change) change(path);
  return file("path.json", path.dump(1));
}

std::string HostileWorkspace::roadmap(const std::function<void(std::string&)>& change) const {
  std::string text = planned_files().roadmap_text;
  if (change) change(text);
  return file("roadmap.json", text);
}

std::map<std::string, std::string> HostileWorkspace::snapshot() const {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir_)) {
    const std::string name = entry.path().lexically_relative(dir_).string();
    if (entry.is_symlink())
      files[name] = "-> " + fs::read_symlink(entry.path()).string();
    else if (entry.is_regular_file())
      files[name] = slurp(entry.path());
    else
      files[name] = entry.is_directory() ? "(directory)" : "(special file)";
  }
  return files;
}

}  // namespace fprm::test
