#pragma once
// What every fuzz target shares: the fuzzer's bytes as a file the readers can open (they take
// paths), in a per-process directory that also holds the open test scene's cube.off, so that a
// fuzzed scene naming "cube.off" reaches the mesh reader.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace fprm::fuzz {

/// The open test scene (tests/data/open_scene), the fixed world of the configuration target.
inline std::string open_scene() { return std::string(FPRM_FUZZ_SCENE_DIR) + "/scene.json"; }

/// Writes the input to `name` in the per-process directory and returns its path.
inline std::string input_file(const std::uint8_t* data, std::size_t size, const std::string& name) {
  namespace fs = std::filesystem;
  static const fs::path directory = [] {
    const fs::path path = fs::temp_directory_path() / ("fprm_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(path);
    fs::copy_file(fs::path(FPRM_FUZZ_SCENE_DIR) / "cube.off", path / "cube.off",
                  fs::copy_options::overwrite_existing);
    return path;
  }();
  const fs::path file = directory / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return file.string();
}

}  // namespace fprm::fuzz
