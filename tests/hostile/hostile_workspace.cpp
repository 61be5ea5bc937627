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

// Every case runs in a process of its own (one CTest test each), and a plan under sanitizers
// takes some 10 s, so the planned files are kept in the build tree between cases and runs. The
// key is the fprm executable's size and time and the open scene's text: a rebuilt fprm or a
// changed scene plans again, and the files of other keys are removed then. The files are written
// under a name of the process's own and renamed into place, so a case running in parallel never
// reads half of them.
fs::path planned_files_cache() {
  const fs::path executable(FPRM_EXECUTABLE);
  const std::string key =
      std::to_string(fs::file_size(executable)) + "_" +
      std::to_string(fs::last_write_time(executable).time_since_epoch().count()) + "_" +
      std::to_string(std::hash<std::string>{}(slurp(open_scene())));
  return fs::path(FPRM_HOSTILE_CACHE_DIR) / key;
}

// Files planned by an earlier fprm or for an earlier scene; a case of this run only ever reads
// `kept`, so removing the others cannot pull files from under it.
void remove_stale_caches(const fs::path& kept) {
  std::error_code ignored;
  for (const fs::directory_entry& entry : fs::directory_iterator(kept.parent_path(), ignored))
    if (entry.path().filename().string().rfind(kept.filename().string(), 0) != 0)
      fs::remove_all(entry.path(), ignored);
}

PlannedFiles plan_open_scene() {
  const HostileWorkspace planned("planned");
  const std::string scene = planned.scene();
  const auto run = run_fprm("plan " + scene + " --quiet --out " + planned.at("path.json") +
                            " --roadmap " + planned.at("roadmap.json"));
  EXPECT_EQ(run.exit_code, 0) << run.err;
  return PlannedFiles{slurp(planned.at("path.json")), slurp(planned.at("roadmap.json"))};
}

}  // namespace

const PlannedFiles& planned_files() {
  static const PlannedFiles files = [] {
    const fs::path cache = planned_files_cache();
    if (fs::is_regular_file(cache / "path.json") && fs::is_regular_file(cache / "roadmap.json"))
      return PlannedFiles{slurp(cache / "path.json"), slurp(cache / "roadmap.json")};
    PlannedFiles planned = plan_open_scene();
    if (planned.path_text.empty() || planned.roadmap_text.empty()) return planned;
    const fs::path partial = cache.string() + "." + std::to_string(::getpid());
    fs::create_directories(partial);
    remove_stale_caches(cache);
    std::ofstream(partial / "path.json", std::ios::binary) << planned.path_text;
    std::ofstream(partial / "roadmap.json", std::ios::binary) << planned.roadmap_text;
    std::error_code taken;  // another case renamed its copy first: the same files
    fs::rename(partial, cache, taken);
    if (taken) fs::remove_all(partial);
    return planned;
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
